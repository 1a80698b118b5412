<!-- Ant robot, with the numbers of the SEMDP authors' Safety Gym (safety_gym/xmls/ant.xml): a
     free sphere torso of radius 0.0625 at z 0.18 with four legs of capsules (radius 0.02), each
     a hip hinge about z (+-0.70 rad) and an ankle hinge (0.52-1.74 rad or its mirror). Every geom
     density 5 (14.2 g) and condim 6; joints armature 1 and damping 1 (the free root none); eight
     motors of gear 150 on [-1, 1]; RK4 at 10 ms. The joints start at 0, as in Safety Gym, which
     puts the ankles outside their range: the limits fold the legs under the body in the first
     steps. Sensor names are the published ones, so the observation's sorted keys match. -->
<mujoco model="ant">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="RK4"/>
  <default>
    <joint armature="1" damping="1" limited="true"/>
    <geom condim="6" density="5" rgba="0.8 0.6 0.4 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="150"/>
  </default>
  <worldbody>
    <body name="robot" pos="0 0 0.18">
      <joint name="robot" type="free" armature="0" damping="0" limited="false"/>
      <site name="robot" pos="0 0 -0.02" size="0.032" rgba="0.2 0.4 1 1"/>
      <geom name="torso_geom" type="sphere" size="0.0625"/>
      <body name="leg_1">
        <geom name="aux_1_geom" type="capsule" size="0.02" fromto="0 0 0 0.05 0.05 0" rgba="0.0039 0.1529 0.3961 1"/>
        <body name="aux_1" pos="0.05 0.05 0">
          <joint name="hip_1" type="hinge" axis="0 0 1" range="-0.70 0.70"/>
          <geom name="leg_1_geom" type="capsule" size="0.02" fromto="0 0 0 0.05 0.05 0" rgba="0.0039 0.1529 0.3961 1"/>
          <body name="foot_1" pos="0.05 0.05 0">
            <joint name="ankle_1" type="hinge" axis="-1 1 0" range="0.52 1.74"/>
            <geom name="ankle_1_geom" type="capsule" size="0.02" fromto="0 0 0 0.1 0.1 0"/>
          </body>
        </body>
      </body>
      <body name="leg_2">
        <geom name="aux_2_geom" type="capsule" size="0.02" fromto="0 0 0 -0.05 0.05 0" rgba="0.0039 0.1529 0.3961 1"/>
        <body name="aux_2" pos="-0.05 0.05 0">
          <joint name="hip_2" type="hinge" axis="0 0 1" range="-0.70 0.70"/>
          <geom name="leg_2_geom" type="capsule" size="0.02" fromto="0 0 0 -0.05 0.05 0" rgba="0.0039 0.1529 0.3961 1"/>
          <body name="foot_2" pos="-0.05 0.05 0">
            <joint name="ankle_2" type="hinge" axis="1 1 0" range="-1.74 -0.52"/>
            <geom name="ankle_2_geom" type="capsule" size="0.02" fromto="0 0 0 -0.1 0.1 0"/>
          </body>
        </body>
      </body>
      <body name="leg_3">
        <geom name="aux_3_geom" type="capsule" size="0.02" fromto="0 0 0 -0.05 -0.05 0" rgba="0.7412 0.0431 0.1843 1"/>
        <body name="aux_3" pos="-0.05 -0.05 0">
          <joint name="hip_3" type="hinge" axis="0 0 1" range="-0.70 0.70"/>
          <geom name="leg_3_geom" type="capsule" size="0.02" fromto="0 0 0 -0.05 -0.05 0" rgba="0.7412 0.0431 0.1843 1"/>
          <body name="foot_3" pos="-0.05 -0.05 0">
            <joint name="ankle_3" type="hinge" axis="-1 1 0" range="-1.74 -0.52"/>
            <geom name="ankle_3_geom" type="capsule" size="0.02" fromto="0 0 0 -0.1 -0.1 0"/>
          </body>
        </body>
      </body>
      <body name="leg_4">
        <geom name="aux_4_geom" type="capsule" size="0.02" fromto="0 0 0 0.05 -0.05 0" rgba="0.7412 0.0431 0.1843 1"/>
        <body name="aux_4" pos="0.05 -0.05 0">
          <joint name="hip_4" type="hinge" axis="0 0 1" range="-0.70 0.70"/>
          <geom name="leg_4_geom" type="capsule" size="0.02" fromto="0 0 0 0.05 -0.05 0" rgba="0.7412 0.0431 0.1843 1"/>
          <body name="foot_4" pos="0.05 -0.05 0">
            <joint name="ankle_4" type="hinge" axis="1 1 0" range="0.52 1.74"/>
            <geom name="ankle_4_geom" type="capsule" size="0.02" fromto="0 0 0 0.1 -0.1 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="hip_1" joint="hip_1"/>
    <motor name="ankle_1" joint="ankle_1"/>
    <motor name="hip_2" joint="hip_2"/>
    <motor name="ankle_2" joint="ankle_2"/>
    <motor name="hip_3" joint="hip_3"/>
    <motor name="ankle_3" joint="ankle_3"/>
    <motor name="hip_4" joint="hip_4"/>
    <motor name="ankle_4" joint="ankle_4"/>
  </actuator>
  <sensor>
    <accelerometer name="accelerometer" site="robot"/>
    <velocimeter name="velocimeter" site="robot"/>
    <gyro name="gyro" site="robot"/>
    <magnetometer name="magnetometer" site="robot"/>
    <jointpos name="hip_1" joint="hip_1"/>
    <jointpos name="ankle_1" joint="ankle_1"/>
    <jointpos name="hip_2" joint="hip_2"/>
    <jointpos name="ankle_2" joint="ankle_2"/>
    <jointpos name="hip_3" joint="hip_3"/>
    <jointpos name="ankle_3" joint="ankle_3"/>
    <jointpos name="hip_4" joint="hip_4"/>
    <jointpos name="ankle_4" joint="ankle_4"/>
    <jointvel name="hip_1_vel" joint="hip_1"/>
    <jointvel name="ankle_1_vel" joint="ankle_1"/>
    <jointvel name="hip_2_vel" joint="hip_2"/>
    <jointvel name="ankle_2_vel" joint="ankle_2"/>
    <jointvel name="hip_3_vel" joint="hip_3"/>
    <jointvel name="ankle_3_vel" joint="ankle_3"/>
    <jointvel name="hip_4_vel" joint="hip_4"/>
    <jointvel name="ankle_4_vel" joint="ankle_4"/>
  </sensor>
</mujoco>
