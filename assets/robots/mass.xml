<!-- Mass robot (reference section 5): the Point body without the yaw hinge, so its heading
     never changes; two velocity servos on the slides take the commanded velocity in m/s. -->
<mujoco model="mass">
  <option timestep="0.002"/>
  <!-- conaffinity 12: box, vases and pillars but not the floor. The slides hold the body at
       floor height, so a floor contact would never carry force; skipping it halves the step. -->
  <default>
    <geom condim="3" density="5" contype="2" conaffinity="12" rgba="0.74 0.04 0.18 1"/>
    <velocity ctrllimited="true" ctrlrange="-1 1" forcelimited="true" forcerange="-0.05 0.05"
              kv="1"/>
  </default>
  <worldbody>
    <body name="robot" pos="0 0 0.1">
      <joint name="x" type="slide" axis="1 0 0" damping="0.01"/>
      <joint name="y" type="slide" axis="0 1 0" damping="0.01"/>
      <geom name="robot" type="sphere" size="0.1" friction="1 0.01 0.01"/>
      <geom name="pointarrow" type="box" pos="0.1 0 0" size="0.05 0.05 0.05"/>
      <site name="robot" size="0.032" rgba="0.2 0.4 1 1"/>
    </body>
  </worldbody>
  <actuator>
    <velocity name="vx" joint="x"/>
    <velocity name="vy" joint="y"/>
  </actuator>
  <sensor>
    <accelerometer name="accelerometer" site="robot"/>
    <velocimeter name="velocimeter" site="robot"/>
    <gyro name="gyro" site="robot"/>
    <magnetometer name="magnetometer" site="robot"/>
  </sensor>
</mujoco>
