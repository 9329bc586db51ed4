<!-- PC1-PC1 (wipe) training scene (paper section 4.2-4.3): a wiping pad (one contact sphere, so
     the contact has a fixed point count) pressed on a plane whose pose is drawn per episode.
     Gravity 0; the hand is a free body welded to a mocap target. -->
<mujoco model="pc1_pc1">
  <compiler angle="radian"/>
  <option timestep="0.005" gravity="0 0 0" cone="elliptic"/>
  <size njmax="100" nconmax="10" nstack="20000"/>
  <visual><global offwidth="640" offheight="480"/></visual>
  <worldbody>
    <light pos="0 -1 1.5" dir="0 0.6 -1"/>
    <body name="surface">
      <!-- top face at z = 0 in the surface frame -->
      <geom name="board" type="box" size="0.4 0.3 0.01" pos="0.15 0 -0.01" contype="0" conaffinity="1" rgba="0.95 0.95 0.95 1"/>
    </body>
    <body name="target" mocap="true"/>
    <body name="hand">
      <freejoint name="hand"/>
      <inertial pos="0 0 0" mass="1.0" diaginertia="0.002 0.002 0.002"/>
      <geom type="box" size="0.03 0.03 0.03" pos="0 0 0.08" contype="0" conaffinity="0" rgba="0.3 0.3 0.3 1"/>
      <body name="tool">
        <inertial pos="0 0 0" mass="0.2" diaginertia="2e-4 2e-4 2e-4"/>
        <site name="ft" pos="0 0 0.03"/>
        <geom name="pad" type="sphere" size="0.02" pos="0 0 0.02" contype="1" conaffinity="0" rgba="0.2 0.4 0.9 1"/>
      </body>
    </body>
  </worldbody>
  <equality>
    <weld name="grip" body1="target" body2="hand"/>
  </equality>
  <sensor>
    <force name="ft_force" site="ft"/>
    <torque name="ft_torque" site="ft"/>
  </sensor>
</mujoco>
