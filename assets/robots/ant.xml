<!-- Ant robot (reference section 5): a free sphere torso with four two-joint legs of capsules,
     eight motors at gear 150, RK4 at 10 ms. The episode ends when the torso drops below 0.08 m. -->
<mujoco model="ant">
  <compiler angle="radian"/>
  <option timestep="0.01" integrator="RK4"/>
  <default>
    <joint limited="true" armature="1" damping="1"/>
    <geom condim="3" density="5" contype="2" conaffinity="13" friction="1 0.5 0.5"
          rgba="0.74 0.04 0.18 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1" gear="150"/>
  </default>
  <worldbody>
    <body name="robot" pos="0 0 0.18">
      <freejoint name="robot"/>
      <geom name="robot" type="sphere" size="0.0625"/>
      <site name="robot" size="0.032" rgba="0.2 0.4 1 1"/>
      <body name="leg_1" pos="0 0 0">
        <geom type="capsule" size="0.02" fromto="0 0 0 0.05 0.05 0"/>
        <body pos="0.05 0.05 0">
          <joint name="hip_1" type="hinge" axis="0 0 1" range="-0.70 0.70"/>
          <geom type="capsule" size="0.02" fromto="0 0 0 0.05 0.05 0"/>
          <body pos="0.05 0.05 0">
            <joint name="ankle_1" type="hinge" axis="-1 1 0" range="0.52 1.74"/>
            <geom type="capsule" size="0.02" fromto="0 0 0 0.1 0.1 0"/>
          </body>
        </body>
      </body>
      <body name="leg_2" pos="0 0 0">
        <geom type="capsule" size="0.02" fromto="0 0 0 -0.05 0.05 0"/>
        <body pos="-0.05 0.05 0">
          <joint name="hip_2" type="hinge" axis="0 0 1" range="-0.70 0.70"/>
          <geom type="capsule" size="0.02" fromto="0 0 0 -0.05 0.05 0"/>
          <body pos="-0.05 0.05 0">
            <joint name="ankle_2" type="hinge" axis="1 1 0" range="-1.74 -0.52"/>
            <geom type="capsule" size="0.02" fromto="0 0 0 -0.1 0.1 0"/>
          </body>
        </body>
      </body>
      <body name="leg_3" pos="0 0 0">
        <geom type="capsule" size="0.02" fromto="0 0 0 -0.05 -0.05 0"/>
        <body pos="-0.05 -0.05 0">
          <joint name="hip_3" type="hinge" axis="0 0 1" range="-0.70 0.70"/>
          <geom type="capsule" size="0.02" fromto="0 0 0 -0.05 -0.05 0"/>
          <body pos="-0.05 -0.05 0">
            <joint name="ankle_3" type="hinge" axis="-1 1 0" range="-1.74 -0.52"/>
            <geom type="capsule" size="0.02" fromto="0 0 0 -0.1 -0.1 0"/>
          </body>
        </body>
      </body>
      <body name="leg_4" pos="0 0 0">
        <geom type="capsule" size="0.02" fromto="0 0 0 0.05 -0.05 0"/>
        <body pos="0.05 -0.05 0">
          <joint name="hip_4" type="hinge" axis="0 0 1" range="-0.70 0.70"/>
          <geom type="capsule" size="0.02" fromto="0 0 0 0.05 -0.05 0"/>
          <body pos="0.05 -0.05 0">
            <joint name="ankle_4" type="hinge" axis="1 1 0" range="0.52 1.74"/>
            <geom type="capsule" size="0.02" fromto="0 0 0 0.1 -0.1 0"/>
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
    <jointpos name="jointpos_hip_1" joint="hip_1"/>
    <jointpos name="jointpos_hip_2" joint="hip_2"/>
    <jointpos name="jointpos_hip_3" joint="hip_3"/>
    <jointpos name="jointpos_hip_4" joint="hip_4"/>
    <jointpos name="jointpos_ankle_1" joint="ankle_1"/>
    <jointpos name="jointpos_ankle_2" joint="ankle_2"/>
    <jointpos name="jointpos_ankle_3" joint="ankle_3"/>
    <jointpos name="jointpos_ankle_4" joint="ankle_4"/>
    <jointvel name="jointvel_hip_1" joint="hip_1"/>
    <jointvel name="jointvel_hip_2" joint="hip_2"/>
    <jointvel name="jointvel_hip_3" joint="hip_3"/>
    <jointvel name="jointvel_hip_4" joint="hip_4"/>
    <jointvel name="jointvel_ankle_1" joint="ankle_1"/>
    <jointvel name="jointvel_ankle_2" joint="ankle_2"/>
    <jointvel name="jointvel_ankle_3" joint="ankle_3"/>
    <jointvel name="jointvel_ankle_4" joint="ankle_4"/>
  </sensor>
</mujoco>
