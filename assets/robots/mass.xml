<!-- Mass robot, with the numbers of the SEMDP authors' Safety Gym (safety_gym/xmls/mass.xml):
     the Point's body (density 1, resting on a condim-6 floor) without the yaw hinge, so its
     heading never changes. Two velocity servos (kv 1) on the slides take the commanded velocity
     in m/s within [-1, 1] and give at most 0.05 N. -->
<mujoco model="mass">
  <option timestep="0.002"/>
  <default>
    <geom condim="6" density="1" rgba="0.74 0.04 0.18 1"/>
    <joint damping="0.001"/>
    <velocity ctrllimited="true" ctrlrange="-1 1" forcelimited="true" forcerange="-0.05 0.05"/>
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
