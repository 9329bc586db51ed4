<!-- RV-RV training scene (paper section 4.2, fig. "RV-RV transition"): a door on a vertical hinge
     at the origin; the hand grasps the handle (weld `grasp` between tool and door) at radius r,
     set per episode. The hand is a free body welded (`grip`) to a mocap target with a soft wrist
     (rotational compliance in N m/rad). Gravity 0. -->
<mujoco model="rv_rv">
  <compiler angle="radian"/>
  <!-- No geom collides (the grasp and the hand are welds, the frame stops the door by the hinge's
       limit): contacts are disabled, which skips mj_collision's broadphase, 15% of mj_step's
       instructions (callgrind), with the same physics bit for bit. -->
  <option timestep="0.005" gravity="0 0 0">
    <flag contact="disable"/>
  </option>
  <size njmax="100" nconmax="10" nstack="20000"/>
  <visual><global offwidth="640" offheight="480"/></visual>
  <worldbody>
    <light pos="0.3 -1.5 1.5" dir="0 0.6 -1"/>
    <geom name="frame" type="box" size="0.02 0.02 0.5" pos="-0.03 0.03 0" contype="0" conaffinity="0" rgba="0.5 0.4 0.3 1"/>
    <body name="door">
      <!-- opening turns the door negative; the frame stops it at 0 (RV-OR: door-close) -->
      <joint name="hinge" type="hinge" axis="0 0 1" damping="1" limited="true" range="-2.6 0"/>
      <inertial pos="0.35 0.015 0" mass="10" diaginertia="0.84 1.24 0.41"/>
      <geom name="plate" type="box" size="0.35 0.015 0.45" pos="0.35 0.015 0" contype="0" conaffinity="0" rgba="0.75 0.6 0.4 1"/>
      <geom name="handle" type="capsule" fromto="0.5 -0.06 -0.05 0.5 -0.06 0.05" size="0.012" contype="0" conaffinity="0" rgba="0.8 0.8 0.8 1"/>
    </body>
    <body name="target" mocap="true" pos="0.5 -0.06 0"/>
    <body name="hand" pos="0.5 -0.06 0">
      <freejoint name="hand"/>
      <inertial pos="0 0 0" mass="1.0" diaginertia="0.002 0.002 0.002"/>
      <geom type="box" size="0.03 0.06 0.03" pos="0 -0.07 0" contype="0" conaffinity="0" rgba="0.3 0.3 0.3 1"/>
      <body name="tool">
        <inertial pos="0 0 0" mass="0.2" diaginertia="2e-4 2e-4 2e-4"/>
        <site name="ft" pos="0 0 0"/>
        <geom type="box" size="0.015 0.015 0.02" contype="0" conaffinity="0" rgba="0.9 0.7 0.1 1"/>
      </body>
    </body>
  </worldbody>
  <equality>
    <weld name="grip" body1="target" body2="hand"/>
    <weld name="grasp" body1="tool" body2="door"/>
  </equality>
  <sensor>
    <force name="ft_force" site="ft"/>
    <torque name="ft_torque" site="ft"/>
  </sensor>
</mujoco>
