<mujoco model="hard-1200012">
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
    <mesh name="obstacle_5_0" content_type="model/stl" file="obstacle_5_0.stl"/>
    <mesh name="obstacle_5_1" content_type="model/stl" file="obstacle_5_1.stl"/>
    <mesh name="obstacle_13" content_type="model/stl" file="obstacle_13.stl"/>
    <mesh name="obstacle_14" content_type="model/stl" file="obstacle_14.stl"/>
    <mesh name="obstacle_21" content_type="model/stl" file="obstacle_21.stl"/>
    <mesh name="obstacle_22_0" content_type="model/stl" file="obstacle_22_0.stl"/>
    <mesh name="obstacle_22_1" content_type="model/stl" file="obstacle_22_1.stl"/>
    <mesh name="obstacle_25" content_type="model/stl" file="obstacle_25.stl"/>
    <mesh name="obstacle_26" content_type="model/stl" file="obstacle_26.stl"/>
    <mesh name="obstacle_30_0" content_type="model/stl" file="obstacle_30_0.stl"/>
    <mesh name="obstacle_30_1" content_type="model/stl" file="obstacle_30_1.stl"/>
    <mesh name="obstacle_31_0" content_type="model/stl" file="obstacle_31_0.stl"/>
    <mesh name="obstacle_31_1" content_type="model/stl" file="obstacle_31_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="4.4825 0.075 0.3" pos="-0.1651 2.8304 0.3" quat="0.530844 0 0 0.847469" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.7107 0.075 0.3" pos="3.6028 -4.9371 0.3" quat="0.530844 0 0 0.847469" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="2.8365 0.075 0.3" pos="-1.7902 -0.5346 0.3" quat="0.23663 0 0 0.9716" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="2.4027 0.075 0.3" pos="3.9458 -3.5047 0.3" quat="0.23663 0 0 0.9716" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="0.7827 0.3" pos="6.6519 3.2213 0.3" type="cylinder"/>
    <geom name="obstacle_5_0" class="obstacle" pos="3.9256 0.1576 0" quat="0.81472 0 0 0.579854" type="mesh" mesh="obstacle_5_0"/>
    <geom name="obstacle_5_1" class="obstacle" pos="3.9256 0.1576 0" quat="0.81472 0 0 0.579854" type="mesh" mesh="obstacle_5_1"/>
    <geom name="obstacle_6" class="obstacle" size="0.3093 0.3" pos="-1.8276 -2.5244 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" size="0.471 0.3" pos="-8.0546 0.7988 0.3" type="cylinder"/>
    <geom name="obstacle_8" class="obstacle" size="0.4183 0.3" pos="-8.3692 0.5031 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="1.274 0.3" pos="5.9919 -3.6754 0.3" type="cylinder"/>
    <geom name="obstacle_10" class="obstacle" size="0.3243 0.3" pos="0.4603 -1.9914 0.3" type="cylinder"/>
    <geom name="obstacle_11" class="obstacle" size="0.4926 0.3" pos="1.4286 0.6345 0.3" type="cylinder"/>
    <geom name="obstacle_12" class="obstacle" size="0.749 0.667 0.3" pos="-4.1 3.4359 0.3" quat="0.839274 0 0 0.543709" type="box"/>
    <geom name="obstacle_13" class="obstacle" pos="-8.222 7.5188 0" quat="0.779017 0 0 0.627003" type="mesh" mesh="obstacle_13"/>
    <geom name="obstacle_14" class="obstacle" pos="4.539 -0.8056 0" quat="0.951137 0 0 0.30877" type="mesh" mesh="obstacle_14"/>
    <geom name="obstacle_15" class="obstacle" size="0.5059 0.3" pos="-0.8621 5.2371 0.3" type="cylinder"/>
    <geom name="obstacle_16" class="obstacle" size="0.371 0.3188 0.3" pos="6.9589 -7.2303 0.3" quat="0.988402 0 0 -0.15186" type="box"/>
    <geom name="obstacle_17" class="obstacle" size="0.7944 0.3" pos="6.865 2.0411 0.3" type="cylinder"/>
    <geom name="obstacle_18" class="obstacle" size="1.0191 0.3" pos="-4.9573 0.5848 0.3" type="cylinder"/>
    <geom name="obstacle_19" class="obstacle" size="1.0055 0.3988 0.3" pos="-4.251 4.5015 0.3" quat="0.767926 0 0 -0.640539" type="box"/>
    <geom name="obstacle_20" class="obstacle" size="0.8104 0.5167 0.3" pos="3.8392 0.1211 0.3" quat="0.819619 0 0 -0.572908" type="box"/>
    <geom name="obstacle_21" class="obstacle" pos="-6.8317 -4.7067 0" quat="0.975799 0 0 0.218669" type="mesh" mesh="obstacle_21"/>
    <geom name="obstacle_22_0" class="obstacle" pos="-5.0921 6.8963 0" quat="0.747138 0 0 0.664668" type="mesh" mesh="obstacle_22_0"/>
    <geom name="obstacle_22_1" class="obstacle" pos="-5.0921 6.8963 0" quat="0.747138 0 0 0.664668" type="mesh" mesh="obstacle_22_1"/>
    <geom name="obstacle_23" class="obstacle" size="0.8325 0.3" pos="7.0271 6.1396 0.3" type="cylinder"/>
    <geom name="obstacle_24" class="obstacle" size="0.5755 0.4519 0.3" pos="-1.1461 -7.845 0.3" quat="0.00889621 0 0 -0.99996" type="box"/>
    <geom name="obstacle_25" class="obstacle" pos="6.9939 -3.6949 0" quat="0.909341 0 0 -0.416053" type="mesh" mesh="obstacle_25"/>
    <geom name="obstacle_26" class="obstacle" pos="-2.629 -2.8501 0" quat="0.926629 0 0 0.375976" type="mesh" mesh="obstacle_26"/>
    <geom name="obstacle_27" class="obstacle" size="0.5435 0.3" pos="0.0004 -4.5338 0.3" type="cylinder"/>
    <geom name="obstacle_28" class="obstacle" size="0.9956 0.3" pos="-5.315 -5.3067 0.3" type="cylinder"/>
    <geom name="obstacle_29" class="obstacle" size="0.3552 0.266 0.3" pos="-7.5673 -7.3725 0.3" quat="0.998992 0 0 0.0448849" type="box"/>
    <geom name="obstacle_30_0" class="obstacle" pos="2.4029 3.2923 0" quat="0.999003 0 0 0.0446352" type="mesh" mesh="obstacle_30_0"/>
    <geom name="obstacle_30_1" class="obstacle" pos="2.4029 3.2923 0" quat="0.999003 0 0 0.0446352" type="mesh" mesh="obstacle_30_1"/>
    <geom name="obstacle_31_0" class="obstacle" pos="-1.9452 7.0532 0" quat="0.861693 0 0 -0.50743" type="mesh" mesh="obstacle_31_0"/>
    <geom name="obstacle_31_1" class="obstacle" pos="-1.9452 7.0532 0" quat="0.861693 0 0 -0.50743" type="mesh" mesh="obstacle_31_1"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
