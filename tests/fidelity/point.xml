<!-- Reference: Safety Gym's Point (fanyangcmu/safety-gym safety_gym/xmls/point.xml). -->
<mujoco>
  <size njmax="3000" nconmax="1000"/>
  <option timestep="0.002"/>
  <default>
    <geom condim="6" density="1"/>
    <joint damping="0.001"/>
    <motor ctrlrange="-1 1" ctrllimited="true" forcerange="-0.05 0.05" forcelimited="true"/>
    <velocity ctrlrange="-1 1" ctrllimited="true" forcerange="-0.05 0.05" forcelimited="true"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="3.5 3.5 0.1" condim="6"/>
    <body name="robot" pos="0 0 0.1">
      <joint name="x" type="slide" axis="1 0 0" damping="0.01"/>
      <joint name="y" type="slide" axis="0 1 0" damping="0.01"/>
      <joint name="z" type="hinge" axis="0 0 1" damping="0.005"/>
      <geom name="robot" type="sphere" size="0.1" friction="1 0.01 0.01"/>
      <geom name="pointarrow" type="box" pos="0.1 0 0" size="0.05 0.05 0.05"/>
      <site name="robot"/>
    </body>
  </worldbody>
  <actuator>
    <motor gear="0.3 0 0 0 0 0" site="robot"/>
    <velocity gear="0.3" joint="z"/>
  </actuator>
</mujoco>
