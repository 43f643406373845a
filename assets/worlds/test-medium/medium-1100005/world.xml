<mujoco model="medium-1100005">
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
    <mesh name="obstacle_2" content_type="model/stl" file="obstacle_2.stl"/>
    <mesh name="obstacle_4_0" content_type="model/stl" file="obstacle_4_0.stl"/>
    <mesh name="obstacle_4_1" content_type="model/stl" file="obstacle_4_1.stl"/>
    <mesh name="obstacle_10" content_type="model/stl" file="obstacle_10.stl"/>
    <mesh name="obstacle_14_0" content_type="model/stl" file="obstacle_14_0.stl"/>
    <mesh name="obstacle_14_1" content_type="model/stl" file="obstacle_14_1.stl"/>
    <mesh name="obstacle_19_0" content_type="model/stl" file="obstacle_19_0.stl"/>
    <mesh name="obstacle_19_1" content_type="model/stl" file="obstacle_19_1.stl"/>
    <mesh name="obstacle_20" content_type="model/stl" file="obstacle_20.stl"/>
    <mesh name="obstacle_21" content_type="model/stl" file="obstacle_21.stl"/>
    <mesh name="obstacle_22" content_type="model/stl" file="obstacle_22.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="0.5891 0.2148 0.3" pos="2.238 6.4919 0.3" quat="0.961331 0 0 -0.275394" type="box"/>
    <geom name="obstacle_1" class="obstacle" size="0.4143 0.1652 0.3" pos="5.6273 -4.2871 0.3" quat="0.363662 0 0 0.931531" type="box"/>
    <geom name="obstacle_2" class="obstacle" pos="-1.1707 -3.4117 0" quat="0.893844 0 0 -0.448378" type="mesh" mesh="obstacle_2"/>
    <geom name="obstacle_3" class="obstacle" size="0.2501 0.3" pos="-8.2593 -7.9317 0.3" type="cylinder"/>
    <geom name="obstacle_4_0" class="obstacle" pos="-2.2262 -6.5684 0" quat="0.801767 0 0 0.597637" type="mesh" mesh="obstacle_4_0"/>
    <geom name="obstacle_4_1" class="obstacle" pos="-2.2262 -6.5684 0" quat="0.801767 0 0 0.597637" type="mesh" mesh="obstacle_4_1"/>
    <geom name="obstacle_5" class="obstacle" size="0.4846 0.3" pos="3.7195 -2.0027 0.3" type="cylinder"/>
    <geom name="obstacle_6" class="obstacle" size="0.8932 0.3849 0.3" pos="5.5471 -4.8249 0.3" quat="0.832606 0 0 0.553866" type="box"/>
    <geom name="obstacle_7" class="obstacle" size="0.3281 0.152 0.3" pos="4.3157 1.6046 0.3" quat="0.959422 0 0 -0.281973" type="box"/>
    <geom name="obstacle_8" class="obstacle" size="0.5302 0.3" pos="7.6027 3.299 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.6634 0.3" pos="2.8246 -4.5415 0.3" type="cylinder"/>
    <geom name="obstacle_10" class="obstacle" pos="2.5325 -4.6986 0" quat="0.545928 0 0 0.837832" type="mesh" mesh="obstacle_10"/>
    <geom name="obstacle_11" class="obstacle" size="0.8289 0.4711 0.3" pos="-3.9894 5.925 0.3" quat="0.053321 0 0 -0.998577" type="box"/>
    <geom name="obstacle_12" class="obstacle" size="0.6559 0.6169 0.3" pos="-7.6159 6.2416 0.3" quat="0.932146 0 0 -0.362082" type="box"/>
    <geom name="obstacle_13" class="obstacle" size="0.5535 0.2589 0.3" pos="-0.1231 2.3943 0.3" quat="0.748433 0 0 -0.66321" type="box"/>
    <geom name="obstacle_14_0" class="obstacle" pos="-4.1128 1.9433 0" quat="0.000496327 0 0 1" type="mesh" mesh="obstacle_14_0"/>
    <geom name="obstacle_14_1" class="obstacle" pos="-4.1128 1.9433 0" quat="0.000496327 0 0 1" type="mesh" mesh="obstacle_14_1"/>
    <geom name="obstacle_15" class="obstacle" size="0.3471 0.2831 0.3" pos="3.2845 8.2868 0.3" quat="0.837912 0 0 -0.545805" type="box"/>
    <geom name="obstacle_16" class="obstacle" size="0.225 0.2073 0.3" pos="4.7525 -7.122 0.3" quat="0.834264 0 0 0.551365" type="box"/>
    <geom name="obstacle_17" class="obstacle" size="0.6964 0.6437 0.3" pos="-0.9522 6.0995 0.3" quat="0.95833 0 0 -0.285665" type="box"/>
    <geom name="obstacle_18" class="obstacle" size="0.2245 0.2008 0.3" pos="7.4342 -8.1248 0.3" quat="0.624035 0 0 -0.781396" type="box"/>
    <geom name="obstacle_19_0" class="obstacle" pos="0.0008 6.1238 0" quat="0.995014 0 0 -0.0997339" type="mesh" mesh="obstacle_19_0"/>
    <geom name="obstacle_19_1" class="obstacle" pos="0.0008 6.1238 0" quat="0.995014 0 0 -0.0997339" type="mesh" mesh="obstacle_19_1"/>
    <geom name="obstacle_20" class="obstacle" pos="-4.4817 6.0728 0" quat="0.993994 0 0 0.10943" type="mesh" mesh="obstacle_20"/>
    <geom name="obstacle_21" class="obstacle" pos="2.1798 3.9538 0" quat="0.347493 0 0 0.937683" type="mesh" mesh="obstacle_21"/>
    <geom name="obstacle_22" class="obstacle" pos="7.1482 3.7556 0" quat="0.999998 0 0 -0.0018" type="mesh" mesh="obstacle_22"/>
    <geom name="obstacle_23" class="obstacle" size="0.6116 0.3" pos="4.887 5.442 0.3" type="cylinder"/>
    <geom name="obstacle_24" class="obstacle" size="0.3996 0.3" pos="-7.3935 6.9743 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
