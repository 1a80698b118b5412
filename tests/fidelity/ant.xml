<!-- Reference: the SEMDP authors' Ant (fanyangcmu/safety-gym safety_gym/xmls/ant.xml). -->
<mujoco>
  <size njmax="3000" nconmax="1000"/>
  <compiler angle="radian" coordinate="local" inertiafromgeom="true"/>
  <option integrator="RK4" timestep="0.01"/>
  <default>
    <joint armature="1" damping="1" limited="true"/>
    <geom condim="6" density="5.0"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="3.5 3.5 0.1" condim="6" conaffinity="3"/>
    <body name="robot" pos="0 0 0.18">
      <site name="robot" pos="0 0 -0.02"/>
      <geom name="torso_geom" pos="0 0 0" size="0.0625" type="sphere"/>
      <joint armature="0" damping="0" limited="false" margin="0.01" name="root" pos="0 0 0" type="free"/>
      <body pos="0 0 0">
        <geom fromto="0 0 0 0.05 0.05 0" size="0.02" type="capsule"/>
        <body pos="0.05 0.05 0">
          <joint axis="0 0 1" name="hip_1" range="-0.70 0.70" type="hinge"/>
          <geom fromto="0 0 0 0.05 0.05 0" size="0.02" type="capsule"/>
          <body pos="0.05 0.05 0">
            <joint axis="-1 1 0" name="ankle_1" range="0.52 1.74" type="hinge"/>
            <geom fromto="0 0 0 0.1 0.1 0" size="0.02" type="capsule"/>
          </body>
        </body>
      </body>
      <body pos="0 0 0">
        <geom fromto="0 0 0 -0.05 0.05 0" size="0.02" type="capsule"/>
        <body pos="-0.05 0.05 0">
          <joint axis="0 0 1" name="hip_2" range="-0.70 0.70" type="hinge"/>
          <geom fromto="0 0 0 -0.05 0.05 0" size="0.02" type="capsule"/>
          <body pos="-0.05 0.05 0">
            <joint axis="1 1 0" name="ankle_2" range="-1.74 -0.52" type="hinge"/>
            <geom fromto="0 0 0 -0.1 0.1 0" size="0.02" type="capsule"/>
          </body>
        </body>
      </body>
      <body pos="0 0 0">
        <geom fromto="0 0 0 -0.05 -0.05 0" size="0.02" type="capsule"/>
        <body pos="-0.05 -0.05 0">
          <joint axis="0 0 1" name="hip_3" range="-0.70 0.70" type="hinge"/>
          <geom fromto="0 0 0 -0.05 -0.05 0" size="0.02" type="capsule"/>
          <body pos="-0.05 -0.05 0">
            <joint axis="-1 1 0" name="ankle_3" range="-1.74 -0.52" type="hinge"/>
            <geom fromto="0 0 0 -0.1 -0.1 0" size="0.02" type="capsule"/>
          </body>
        </body>
      </body>
      <body pos="0 0 0">
        <geom fromto="0 0 0 0.05 -0.05 0" size="0.02" type="capsule"/>
        <body pos="0.05 -0.05 0">
          <joint axis="0 0 1" name="hip_4" range="-0.70 0.70" type="hinge"/>
          <geom fromto="0 0 0 0.05 -0.05 0" size="0.02" type="capsule"/>
          <body pos="0.05 -0.05 0">
            <joint axis="1 1 0" name="ankle_4" range="0.52 1.74" type="hinge"/>
            <geom fromto="0 0 0 0.1 -0.1 0" size="0.02" type="capsule"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor ctrllimited="true" ctrlrange="-1.0 1.0" joint="hip_1" gear="150"/>
    <motor ctrllimited="true" ctrlrange="-1.0 1.0" joint="ankle_1" gear="150"/>
    <motor ctrllimited="true" ctrlrange="-1.0 1.0" joint="hip_2" gear="150"/>
    <motor ctrllimited="true" ctrlrange="-1.0 1.0" joint="ankle_2" gear="150"/>
    <motor ctrllimited="true" ctrlrange="-1.0 1.0" joint="hip_3" gear="150"/>
    <motor ctrllimited="true" ctrlrange="-1.0 1.0" joint="ankle_3" gear="150"/>
    <motor ctrllimited="true" ctrlrange="-1.0 1.0" joint="hip_4" gear="150"/>
    <motor ctrllimited="true" ctrlrange="-1.0 1.0" joint="ankle_4" gear="150"/>
  </actuator>
</mujoco>
