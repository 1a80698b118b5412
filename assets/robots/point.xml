<!-- Point robot (reference section 5): a sphere with a front marker; slides in x and y, turns
     about z. Actuator 0 pushes along the body's x axis, actuator 1 is a velocity servo on the
     yaw hinge. Written for semdp; the arena builder adds the floor and objects. -->
<mujoco model="point">
  <option timestep="0.002"/>
  <!-- conaffinity 12: box, vases and pillars but not the floor. The slides hold the body at
       floor height, so a floor contact would never carry force; skipping it halves the step. -->
  <default>
    <geom condim="3" density="5" contype="2" conaffinity="12" rgba="0.74 0.04 0.18 1"/>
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
