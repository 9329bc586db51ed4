<!-- PR-PR training scene (paper section 4.2): a peg grasped by the hand slides in a square
     channel (prismatic constraint: C in both directions orthogonal to the axis). Gravity 0; the
     hand is a free body welded to a mocap target; the peg's two contact spheres sit in the jointless
     child body `tool`, with the wrist F/T site. Stiffness, damping, friction, clearance and the
     channel pose are set per episode by envs/pr_pr.cc from the env config. -->
<mujoco model="pr_pr">
  <compiler angle="radian"/>
  <option timestep="0.005" gravity="0 0 0" cone="elliptic"/>
  <size njmax="200" nconmax="50" nstack="20000"/>
  <visual><global offwidth="640" offheight="480"/></visual>
  <worldbody>
    <light pos="0 -1 1.5" dir="0 0.6 -1"/>
    <body name="channel">
      <!-- walls along +x; inner faces at +-(peg radius + clearance), set at run time -->
      <geom name="wall_py" type="box" size="0.35 0.005 0.03" pos="0.15 0.016 0" contype="0" conaffinity="1" rgba="0.6 0.6 0.7 0.35"/>
      <geom name="wall_ny" type="box" size="0.35 0.005 0.03" pos="0.15 -0.016 0" contype="0" conaffinity="1" rgba="0.6 0.6 0.7 0.35"/>
      <geom name="wall_pz" type="box" size="0.35 0.03 0.005" pos="0.15 0 0.016" contype="0" conaffinity="1" rgba="0.6 0.6 0.7 0.35"/>
      <geom name="wall_nz" type="box" size="0.35 0.03 0.005" pos="0.15 0 -0.016" contype="0" conaffinity="1" rgba="0.6 0.6 0.7 0.35"/>
      <!-- end stop (PR-OP: the closed drawer); moved into place per episode, far away otherwise -->
      <geom name="stop" type="box" size="0.005 0.03 0.03" pos="10 0 0" contype="0" conaffinity="1" rgba="0.7 0.3 0.3 0.8"/>
    </body>
    <body name="target" mocap="true"/>
    <body name="hand">
      <freejoint name="hand"/>
      <inertial pos="0 0 0" mass="1.0" diaginertia="0.002 0.002 0.002"/>
      <geom type="box" size="0.02 0.03 0.03" pos="-0.09 0 0" contype="0" conaffinity="0" rgba="0.3 0.3 0.3 1"/>
      <body name="tool">
        <inertial pos="0 0 0" mass="0.2" diaginertia="2e-4 2e-4 2e-4"/>
        <site name="ft" pos="0 0 0"/>
        <geom name="peg_back" type="sphere" size="0.01" pos="-0.05 0 0" contype="1" conaffinity="0" rgba="0.9 0.7 0.1 1"/>
        <geom name="peg_front" type="sphere" size="0.01" pos="0.05 0 0" contype="1" conaffinity="0" rgba="0.9 0.7 0.1 1"/>
        <geom type="capsule" fromto="-0.05 0 0 0.05 0 0" size="0.008" contype="0" conaffinity="0" rgba="0.9 0.7 0.1 1"/>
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
