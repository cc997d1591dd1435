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
  <aerodynamics>
    <axis nam