<!-- A torque-limited pendulum for swing-up: the small control task with a known reward that the
     learners (SAC, IPMD) are validated on. 0.5 kg point mass on a 1 m massless rod, g = 10: theta-ddot = 10 sin(theta) + 2 u. -->
<mujoco model="pendulum">
  <compiler angle="radian"/>
  <option timestep="0.01" gravity="0 0 -10" integrator="RK4"/>
  <worldbody>
    <body name="pole">
      <joint name="hinge" type="hinge" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0 0 0 1" size="0.02" mass="0" contype="0" conaffinity="0"/>
      <geom type="sphere" pos="0 0 1" size="0.05" mass="0.5" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <actuator>
    <motor name="torque" joint="hinge" gear="1" ctrlrange="-2 2" ctrllimited="true"/>
  </actuator>
</mujoco>
