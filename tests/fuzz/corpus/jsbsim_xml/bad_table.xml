<?xml version="1.0"?>
<!-- SPDX-License-Identifier: Apache-2.0 (an aerolpv fuzz seed, not from JSBSim) -->
<fdm_config name="tiny" version="2.0">
  <metrics>
    <wingarea unit="M2"> 100 </wingarea>
    <wingspan unit="M"> 30 </wingspan>
    <chord unit="M"> 3.5 </chord>
    <location name="AERORP" unit="M"> <x> 10 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <iyy unit="KG*M2"> 2.0e6 </iyy>
    <emptywt unit="KG"> 30000 </emptywt>
    <location name="CG" unit="M"> <x> 10.2 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>
  <propulsion>
    <engine file="fan">
      <thruster file="direct">
        <location unit="M"> <x> 9 </x> <y> 0 </y> <z> -1 </z> </location>
      </thruster>
    </engine>
  </propulsion>
  <flight_control name="tiny">
    <channel name="Pitch">
      <aerosurface_scale name="Elevator Control">
        <input>fcs/elevator-cmd-norm</input>
        <range> <min> -0.3 </min> <max> 0.3 </max> </range>
        <output>fcs/elevator-pos-rad</output>
      </aerosurface_scale>
    </channel>
  </flight_control>
  <aerodynamics>
    <axis name="LIFT">
      <function name="aero/coefficient/CL">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar>aero/alpha-rad</independentVar>
            <tableData>
              0.2  1.0
              0.1  x
            </tableData>
          </table>
        </product>
      </function>
    </axis>
    <axis name="DRAG">
      <function name="aero/coefficient/CD">
        <product> <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <value> 0.03 </value> </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/coefficient/Cm">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property> <property>metrics/cbarw-ft</property>
          <sum>
            <product> <value> -0.8 </value> <property>aero/alpha-rad</property> </product>
            <product> <value> -1.1 </value> <property>fcs/elevator-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
