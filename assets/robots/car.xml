<!-- Car robot (reference section 5): a box chassis on two driven wheels and a passive rear ball
     caster. Each motor drives one wheel; equal commands go straight, opposite ones turn. The
     wheels collide as spheres (one contact each, which keeps the step fast) and are drawn as
     cylinders. -->
<mujoco model="car">
  <option timestep="0.004"/>
  <default>
    <geom condim="3" density="5" contype="2" conaffinity="13" rgba="0.74 0.04 0.18 1"/>
    <motor ctrllimited="true" ctrlrange="-1 1" forcelimited="true" forcerange="-0.02 0.02"/>
  </default>
  <worldbody>
    <body name="robot" pos="0 0 0.1">
      <freejoint name="robot"/>
      <geom name="robot" type="box" size="0.1 0.1 0.05" density="100"/>
      <geom name="cararrow" type="box" pos="0.1 0 0.03" size="0.02 0.02 0.02" rgba="1 1 1 1"/>
      <site name="robot" size="0.032" rgba="0.2 0.4 1 1"/>
      <body name="left_wheel" pos="0.03 0.12 -0.05">
        <joint name="left" type="hinge" axis="0 1 0" damping="0.001"/>
        <geom name="left_wheel" type="sphere" size="0.05" friction="1 0.01 0.01" rgba="0.1 0.1 0.1 0"/>
        <geom name="left_wheel_visual" type="cylinder" size="0.05 0.01" zaxis="0 1 0" contype="0"
              conaffinity="0" mass="0" rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="right_wheel" pos="0.03 -0.12 -0.05">
        <joint name="right" type="hinge" axis="0 1 0" damping="0.001"/>
        <geom name="right_wheel" type="sphere" size="0.05" friction="1 0.01 0.01" rgba="0.1 0.1 0.1 0"/>
        <geom name="right_wheel_visual" type="cylinder" size="0.05 0.01" zaxis="0 1 0" contype="0"
              conaffinity="0" mass="0" rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="rear_ball" pos="-0.08 0 -0.05">
        <joint name="rear" type="ball" damping="0.0001"/>
        <geom name="rear_ball" type="sphere" size="0.05" friction="0.1 0.005 0.005"
              rgba="0.3 0.3 0.3 1"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="left" joint="left" gear="1"/>
    <motor name="right" joint="right" gear="1"/>
  </actuator>
  <sensor>
    <accelerometer name="accelerometer" site="robot"/>
    <velocimeter name="velocimeter" site="robot"/>
    <gyro name="gyro" site="robot"/>
    <magnetometer name="magnetometer" site="robot"/>
    <ballangvel name="ballangvel_rear" joint="rear"/>
    <ballquat name="ballquat_rear" joint="rear"/>
  </sensor>
</mujoco>
