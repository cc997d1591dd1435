<?xml version="1.0"?>
<!-- SPDX-License-Identifier: Apache-2.0 (an aerolpv fuzz seed, not from JSBSim) -->
<fdm_config name="toyjet" version="2.0">
  <metrics>
    <wingarea unit="FT2"> 1000 </wingarea>
    <wingspan unit="FT"> 100 </wingspan>
    <chord unit="FT"> 10 </chord>
    <htailarea unit="FT2"> 200 </htailarea>
    <htailarm unit="FT"> 40 </htailarm>
    <location name="AERORP" unit="IN"> <x> 500 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <iyy unit="SLUG*FT2"> 1.0e6 </iyy>
    <emptywt unit="LBS"> 50000 </emptywt>
    <location name="CG" unit="IN"> <x> 510 </x> <y> 0 </y> <z> -10 </z> </location>
    <pointmass name="crew">
      <weight unit="LBS"> 1000 </weight>
      <location unit="IN"> <x> 300 </x> <y> 0 </y> <z> 0 </z> </location>
    </pointmass>
  </mass_balance>
  <propulsion>
    <engine file="fan">
      <thruster file="direct">
        <location unit="IN"> <x> 400 </x> <y> -100 </y> <z> -50 </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 2 </pitch> <yaw> 0 </yaw> </orient>
      </thruster>
    </engine>
    <engine file="fan">
      <thruster file="direct">
        <location unit="IN"> <x> 400 </x> <y> 100 </y> <z> -50 </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 2 </pitch> <yaw> 0 </yaw> </orient>
      </thruster>
    </engine>
    <tank type="FUEL">
      <location unit="IN"> <x> 520 </x> <y> 0 </y> <z> -20 </z> </location>
      <capacity unit="LBS"> 20000 </capacity>
      <contents unit="LBS"> 10000 </contents>
    </tank>
  </propulsion>
  <flight_control name="toy">
    <channel name="Pitch">
      <aerosurface_scale name="Elevator Control">
        <input>fcs/elevator-cmd-norm</input>
        <range> <min> -0.35 </min> <max> 0.3 </max> </range>
        <output>fcs/elevator-pos-rad</output>
      </aerosurface_scale>
    </channel>
  </flight_control>
  <aerodynamics>
    <function name="aero/function/kmach">
      <description>a Mach factor on the lift slope</description>
      <table>
        <independentVar>velocities/mach</independentVar>
        <tableData>
          0.0  1.0
          0.5  1.1
          0.9  1.3
        </tableData>
      </table>
    </function>
    <axis name="LIFT">
      <function name="aero/coefficient/CLalpha">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/function/kmach</property>
          <table>
            <independentVar>aero/alpha-rad</independentVar>
            <tableData>
              -0.2  -1.0
               0.0   0.2
               0.2   1.5
               0.4   1.9
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/coefficient/CLadot">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/ci2vel</property>
          <property>aero/alphadot-rad_sec</property>
          <value> 2.0 </value>
        </product>
      </function>
      <function name="aero/coefficient/CLde">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>fcs/elevator-pos-rad</property>
          <value> 0.4 </value>
        </product>
      </function>
    </axis>
    <axis name="DRAG">
      <function name="aero/coefficient/CD">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <sum>
            <value> 0.02 </value>
            <product> <value> 0.05 </value> <property>aero/cl-squared</property> </product>
            <product> <value> 0.01 </value> <property>gear/gear-pos-norm</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/coefficient/Cm">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <sum>
            <product> <value> -0.5 </value> <property>aero/alpha-rad</property> </product>
            <product> <value> -1.2 </value> <property>fcs/elevator-pos-rad</property> </product>
            <product> <value> -15 </value> <property>aero/ci2vel</property> <property>velocities/q-aero-rad_sec</property> </product>
            <product> <value> -6 </value> <property>aero/ci2vel</property> <property>aero/alphadot-rad_sec</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/coefficient/CYb">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/beta-rad</property>
          <value> -1 </value>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
