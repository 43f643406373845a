<mujoco model="pioneer_3at">
  <compiler angle="radian" autolimits="true"/>

  <!--
    Physics options tuned for skid-steer contact (see docs/calibration.md). p3at_mj/scene.py uses
    this file as the parent spec, so they hold; a spec that attaches this robot as a child keeps
    its own <option> and must call p3at_mj.robot.copy_physics_options(spec). The solver
    tolerance 1e-5 (MuJoCo's default 1e-8) ends the constraint solve earlier and leaves every
    calibration figure unchanged to its printed digits; it is what P3AT-Nav-v1 changed.
  -->
  <option timestep="0.01" integrator="implicitfast" cone="elliptic" impratio="1" tolerance="1e-5">
    <!-- Mid-phase culling costs more than it saves for a few dozen geoms (benchmarks/physics_speed.py). -->
    <flag midphase="disable"/>
  </option>

  <default>
    <default class="p3at">
      <!--
        Wheels: armature = reflected motor rotor inertia (order 4e-5 kg m^2 x 49.8^2 gearing);
        velocity servo kv 50 N m s/rad, saturating at 6 N m (about twice the wheel torque at the
        friction limit, 0.9 x 29 N x 0.111 m). Collision: a sphere of the wheel radius (one
        clean contact point with the floor, the cheapest pair MuJoCo has) with isotropic Coulomb
        friction 0.9, condim 3 (no torsional/rolling friction), a soft "tyre" (solimp dmin 0
        over 6 mm: 3.64 mm static deflection), priority 1 so these wheel parameters win against
        any floor. margin 3.64 mm = that deflection: the contact holds the robot with the sphere
        just touching the floor, so the wheel rolls on its 0.111 m radius (no loaded-radius
        error in odometry or chi). contype 2 / conaffinity 0: a wheel collides only with geoms
        whose conaffinity has bit 2, the floor (scene.xml; p3at_mj/scene.py sets it on the
        worlds' floors); obstacles meet the chassis box, which covers the wheels' footprint.
        See docs/calibration.md.
      -->
      <default class="wheel">
        <joint type="hinge" axis="0 1 0" armature="0.1" damping="0.0" frictionloss="0"/>
        <velocity kv="50" ctrlrange="-10.81 10.81" forcerange="-6 6"/>
        <default class="wheel_collision">
          <geom type="sphere" size="0.111" group="3" condim="3" friction="0.9 0 0" priority="1"
            solref="0.03 1" solimp="0 0.95 0.006 0.5 2" margin="0.00364" contype="2"
            conaffinity="0" mass="0.5" rgba="0.2 0.2 0.2 0"/>
        </default>
        <default class="wheel_visual">
          <geom type="cylinder" size="0.111 0.0475" quat="0.7071068 0.7071068 0 0" group="2"
            contype="0" conaffinity="0" density="0" material="tire"/>
        </default>
      </default>
      <default class="visual">
        <geom type="box" group="2" contype="0" conaffinity="0" density="0" material="body"/>
      </default>
      <default class="collision">
        <geom type="box" group="3" condim="3" friction="0.5 0.005 0.0001" rgba="0.5 0.1 0.1 0"/>
      </default>
      <site group="4" rgba="0 1 0 1" size="0.01"/>
    </default>
  </default>

  <asset>
    <material name="body" rgba="0.75 0.1 0.1 1"/>
    <material name="top" rgba="0.15 0.15 0.15 1"/>
    <material name="tire" rgba="0.1 0.1 0.1 1"/>
    <material name="sensor" rgba="0.9 0.9 0.2 1"/>
  </asset>

  <worldbody>
    <!-- base_link: centred between the four axles, at axle height (0.111 m above the floor). -->
    <body name="base_link" pos="0 0 0.111" childclass="p3at">
      <freejoint name="root"/>
      <inertial pos="0 0 0.03" mass="9.8" diaginertia="0.18 0.27 0.35"/>
      <geom name="chassis" class="collision" size="0.254 0.2485 0.1085" pos="0 0 0.0575" mass="0"/>
      <geom name="body_visual" class="visual" size="0.21 0.135 0.1" pos="0 0 0.055"/>
      <geom name="top_plate" class="visual" size="0.254 0.19 0.005" pos="0 0 0.161" material="top"/>
      <geom name="front_bumper" class="visual" size="0.02 0.19 0.035" pos="0.234 0 0.02"
        material="top"/>
      <geom name="rear_bumper" class="visual" size="0.02 0.19 0.035" pos="-0.234 0 0.02"
        material="top"/>
      <site name="imu" pos="0 0 0.05"/>
      <!-- A 9-ray planar range sensor on a mast: rays at 0.33 m above the floor. -->
      <body name="lidar" pos="0 0 0.219">
        <inertial pos="0 0 0" mass="0.2" diaginertia="0.0003 0.0003 0.0003"/>
        <geom name="lidar_mast" class="visual" type="cylinder" size="0.02 0.027" pos="0 0 -0.029"
          material="sensor"/>
        <geom name="lidar_head" class="visual" type="cylinder" size="0.04 0.02" material="sensor"/>
        <site name="lidar"/>
        <site name="ray_0" zaxis="0 -1 0"/>
        <site name="ray_1" zaxis="0.3826834 -0.9238795 0"/>
        <site name="ray_2" zaxis="0.7071068 -0.7071068 0"/>
        <site name="ray_3" zaxis="0.9238795 -0.3826834 0"/>
        <site name="ray_4" zaxis="1 0 0"/>
        <site name="ray_5" zaxis="0.9238795 0.3826834 0"/>
        <site name="ray_6" zaxis="0.7071068 0.7071068 0"/>
        <site name="ray_7" zaxis="0.3826834 0.9238795 0"/>
        <site name="ray_8" zaxis="0 1 0"/>
      </body>
      <body name="front_left_wheel_link" pos="0.1345 0.197 0">
        <joint name="front_left_wheel" class="wheel"/>
        <geom name="front_left_wheel" class="wheel_collision"/>
        <geom class="wheel_visual"/>
      </body>
      <body name="front_right_wheel_link" pos="0.1345 -0.197 0">
        <joint name="front_right_wheel" class="wheel"/>
        <geom name="front_right_wheel" class="wheel_collision"/>
        <geom class="wheel_visual"/>
      </body>
      <body name="rear_left_wheel_link" pos="-0.1345 0.197 0">
        <joint name="rear_left_wheel" class="wheel"/>
        <geom name="rear_left_wheel" class="wheel_collision"/>
        <geom class="wheel_visual"/>
      </body>
      <body name="rear_right_wheel_link" pos="-0.1345 -0.197 0">
        <joint name="rear_right_wheel" class="wheel"/>
        <geom name="rear_right_wheel" class="wheel_collision"/>
        <geom class="wheel_visual"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <velocity name="front_left_wheel" joint="front_left_wheel" class="wheel"/>
    <velocity name="front_right_wheel" joint="front_right_wheel" class="wheel"/>
    <velocity name="rear_left_wheel" joint="rear_left_wheel" class="wheel"/>
    <velocity name="rear_right_wheel" joint="rear_right_wheel" class="wheel"/>
  </actuator>

  <sensor>
    <!-- Rangefinders: recomputed once per 0.1 s control period, see p3at_mj/robot.py. -->
    <rangefinder name="range_0" site="ray_0" cutoff="10" nsample="1" interval="0.1 -0.015"/>
    <rangefinder name="range_1" site="ray_1" cutoff="10" nsample="1" interval="0.1 -0.015"/>
    <rangefinder name="range_2" site="ray_2" cutoff="10" nsample="1" interval="0.1 -0.015"/>
    <rangefinder name="range_3" site="ray_3" cutoff="10" nsample="1" interval="0.1 -0.015"/>
    <rangefinder name="range_4" site="ray_4" cutoff="10" nsample="1" interval="0.1 -0.015"/>
    <rangefinder name="range_5" site="ray_5" cutoff="10" nsample="1" interval="0.1 -0.015"/>
    <rangefinder name="range_6" site="ray_6" cutoff="10" nsample="1" interval="0.1 -0.015"/>
    <rangefinder name="range_7" site="ray_7" cutoff="10" nsample="1" interval="0.1 -0.015"/>
    <rangefinder name="range_8" site="ray_8" cutoff="10" nsample="1" interval="0.1 -0.015"/>
    <!-- The IMU too: computed once per control period (the accelerometer costs a dynamics pass). -->
    <accelerometer name="imu_acc" site="imu" nsample="1" interval="0.1 -0.015"/>
    <gyro name="imu_gyro" site="imu" nsample="1" interval="0.1 -0.015"/>
  </sensor>

  <keyframe>
    <key name="home" qpos="0 0 0.111 1 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
