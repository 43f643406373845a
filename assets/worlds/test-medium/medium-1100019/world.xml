<mujoco model="medium-1100019">
  <compiler angle="radian" meshdir="meshes"/>

  <default>
    <default class="obstacle">
      <geom group="1" friction="0.8" rgba="0.55 0.45 0.35 1"/>
    </default>
    <default class="arena_wall">
      <geom type="box" group="1" rgba="0.6 0.6 0.65 1"/>
    </default>
  </default>

  <asset>
    <texture type="2d" colorspace="auto" name="grid" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" markrgb="0.2 0.3 0.4" width="128" height="128"/>
    <material name="grid" texture="grid" texuniform="true" reflectance="0.1"/>
    <mesh name="obstacle_7_0" content_type="model/stl" file="obstacle_7_0.stl"/>
    <mesh name="obstacle_7_1" content_type="model/stl" file="obstacle_7_1.stl"/>
    <mesh name="obstacle_8" content_type="model/stl" file="obstacle_8.stl"/>
    <mesh name="obstacle_11" content_type="model/stl" file="obstacle_11.stl"/>
    <mesh name="obstacle_13_0" content_type="model/stl" file="obstacle_13_0.stl"/>
    <mesh name="obstacle_13_1" content_type="model/stl" file="obstacle_13_1.stl"/>
    <mesh name="obstacle_17" content_type="model/stl" file="obstacle_17.stl"/>
    <mesh name="obstacle_18_0" content_type="model/stl" file="obstacle_18_0.stl"/>
    <mesh name="obstacle_18_1" content_type="model/stl" file="obstacle_18_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="1.4197 0.075 0.3" pos="-5.7828 5.6819 0.3" quat="0.645934 0 0 -0.763393" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="1.4197 0.075 0.3" pos="-7.2003 5.9199 0.3" quat="0.645934 0 0 -0.763393" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="2.6936 0.075 0.3" pos="7.769 3.8477 0.3" quat="0.761774 0 0 -0.647843" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="2.6936 0.075 0.3" pos="6.3419 3.6156 0.3" quat="0.761774 0 0 -0.647843" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="0.2808 0.2241 0.3" pos="-4.579 -2.633 0.3" quat="0.366269 0 0 0.930509" type="box"/>
    <geom name="obstacle_5" class="obstacle" size="0.398 0.3" pos="-5.7322 2.6546 0.3" type="cylinder"/>
    <geom name="obstacle_6" class="obstacle" size="0.2241 0.3" pos="-5.2151 2.6428 0.3" type="cylinder"/>
    <geom name="obstacle_7_0" class="obstacle" pos="3.0664 -1.0004 0" quat="0.89999 0 0 0.435911" type="mesh" mesh="obstacle_7_0"/>
    <geom name="obstacle_7_1" class="obstacle" pos="3.0664 -1.0004 0" quat="0.89999 0 0 0.435911" type="mesh" mesh="obstacle_7_1"/>
    <geom name="obstacle_8" class="obstacle" pos="-5.148 5.9911 0" quat="0.998342 0 0 -0.0575682" type="mesh" mesh="obstacle_8"/>
    <geom name="obstacle_9" class="obstacle" size="0.5185 0.3" pos="-0.2096 -4.7867 0.3" type="cylinder"/>
    <geom name="obstacle_10" class="obstacle" size="0.3807 0.3" pos="-4.2626 0.0741 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" pos="2.367 6.3072 0" quat="0.0955503 0 0 0.995425" type="mesh" mesh="obstacle_11"/>
    <geom name="obstacle_12" class="obstacle" size="0.2882 0.3" pos="-0.7666 5.6434 0.3" type="cylinder"/>
    <geom name="obstacle_13_0" class="obstacle" pos="2.2305 1.4898 0" quat="0.682002 0 0 0.73135" type="mesh" mesh="obstacle_13_0"/>
    <geom name="obstacle_13_1" class="obstacle" pos="2.2305 1.4898 0" quat="0.682002 0 0 0.73135" type="mesh" mesh="obstacle_13_1"/>
    <geom name="obstacle_14" class="obstacle" size="0.8652 0.3" pos="-7.7946 -0.9324 0.3" type="cylinder"/>
    <geom name="obstacle_15" class="obstacle" size="0.314 0.3" pos="-0.6173 -8.3832 0.3" type="cylinder"/>
    <geom name="obstacle_16" class="obstacle" size="0.6266 0.5744 0.3" pos="-7.4709 0.1231 0.3" quat="0.998227 0 0 -0.0595148" type="box"/>
    <geom name="obstacle_17" class="obstacle" pos="-7.2477 7.4745 0" quat="0.946123 0 0 -0.323807" type="mesh" mesh="obstacle_17"/>
    <geom name="obstacle_18_0" class="obstacle" pos="3.4235 -0.8917 0" quat="0.463682 0 0 -0.886002" type="mesh" mesh="obstacle_18_0"/>
    <geom name="obstacle_18_1" class="obstacle" pos="3.4235 -0.8917 0" quat="0.463682 0 0 -0.886002" type="mesh" mesh="obstacle_18_1"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
