<!-- Point robot, with the numbers of the SEMDP authors' Safety Gym (safety_gym/xmls/point.xml):
     a sphere of radius 0.1 with a box marker in front, density 1 (5.2 g), resting on the floor
     (condim 6, the sphere's friction 1 / 0.01 / 0.01). Slides in x and y (damping 0.01) and turns
     about z (damping 0.005). Actuator 0 pushes along the body's x axis (gear 0.3), actuator 1 is
     a velocity servo on the yaw hinge (gear 0.3); both take [-1, 1] and give at most 0.05.
     Written for semdp; the arena builder adds the floor and the objects. -->
<mujoco model="point">
  <option timestep="0.002"/>
  <!-- A default class reaches every geom of the arena (box, vases, pillars too), as the
       published file's does: condim 6 everywhere. -->
  <default>
    <geom condim="6" density="1" rgba="0.74 0.04 0.18 1"/>
    <joint damping="0.001"/>
    <motor ctrllimited="true" ctrlrange="-1 1" forcelimited="true" forcerange="-0.05 0.05"/>
    <velocity ctrllimited="true" ctrlrange="-1 1" forcelimited="true" forcerange="-0.05 0.05"/>
  </default>
  <worldbody>
    <body name="robot" pos="0 0 0.1">
      <joint name="x" type="slide" axis="1 0 0" damping="0.01"/>
      <joint name="y" type="slide" axis="0 1 0" damping="0.01"/>
      <joint name="z" type="hinge" axis="0 0 1" damping="0.005"/>
      <geom name="robot" type="sphere" size="0.1" friction="1 0.01 0.01"/>
      <geom name="pointarrow" type="box" pos="0.1 0 0" size="0.05 0.05 0.05"/>
      <site name="robot" size="0.032" rgba="0.2 0.4 1 1"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="x" site="robot" gear="0.3 0 0 0 0 0"/>
    <velocity name="z" joint="z" gear="0.3"/>
  </actuator>
  <sensor>
    <accelerometer name="accelerometer" site="robot"/>
    <velocimeter name="velocimeter" site="robot"/>
    <gyro name="gyro" site="robot"/>
    <magnetometer name="magnetometer" site="robot"/>
  </sensor>
</mujoco>
