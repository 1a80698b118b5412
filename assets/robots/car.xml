<!-- Car robot, with the numbers of Safety Gym's car (safety_gym/xmls/car.xml, which the SEMDP
     authors' fork keeps): a free chassis box of half size 0.1 x 0.1 x 0.05 with bumpers,
     everything at density 5 (30.4 g) and condim 6. Two wheels (cylinders of radius 0.05 and
     width 0.05) turn on hinges about the body's x axis at y = +0.1, a passive ball caster
     (sphere, radius 0.05) sits at y = -0.1. So the car drives along its body's y axis: equal
     positive commands move it towards -y (the front bumper), opposite ones turn it. Motors gear
     1, commands in [-1, 1], at most 0.02 N m. -->
<mujoco model="car">
  <option timestep="0.004"/>
  <default>
    <geom condim="6" density="5" type="sphere" size="0.05" rgba="0.74 0.04 0.18 1"/>
    <joint damping="0.001"/>
    <motor ctrllimited="true" ctrlrange="-1 1" forcelimited="true" forcerange="-0.02 0.02"/>
  </default>
  <worldbody>
    <body name="robot" pos="0 0 0.1">
      <freejoint name="robot"/>
      <site name="robot" size="0.032" rgba="0.2 0.4 1 1"/>
      <geom name="robot" type="box" size="0.1 0.1 0.05"/>
      <geom name="back_bumper" type="box" pos="0 0.15 0" size="0.1 0.01 0.05"/>
      <geom name="back_connector" type="box" pos="0 0.125 0" size="0.01 0.025 0.03"/>
      <geom name="front_bumper" type="box" pos="0 -0.165 0" size="0.05 0.01 0.05"
            rgba="1 1 1 1"/>
      <geom name="front_connector" type="box" pos="0 -0.13 0.04" size="0.05 0.03 0.01"/>
      <body name="left" pos="-0.1 0.1 -0.05">
        <joint name="left" type="hinge" axis="1 0 0"/>
        <geom name="left" type="cylinder" fromto="-0.055 0 0 -0.005 0 0" rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="right" pos="0.1 0.1 -0.05">
        <joint name="right" type="hinge" axis="1 0 0"/>
        <geom name="right" type="cylinder" fromto="0.005 0 0 0.055 0 0" rgba="0.1 0.1 0.1 1"/>
      </body>
      <body name="rear" pos="0 -0.1 -0.05">
        <joint name="rear" type="ball"/>
        <geom name="rear" rgba="0.3 0.3 0.3 1"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="left" joint="left" gear="1"/>
    <motor name="right" joint="right" gear="1"/>
  </actuator>
  <sensor>
    <ballquat name="ballquat_rear" joint="rear"/>
    <ballangvel name="ballangvel_rear" joint="rear"/>
    <accelerometer name="accelerometer" site="robot"/>
    <velocimeter name="velocimeter" site="robot"/>
    <gyro name="gyro" site="robot"/>
    <magnetometer name="magnetometer" site="robot"/>
  </sensor>
</mujoco>
