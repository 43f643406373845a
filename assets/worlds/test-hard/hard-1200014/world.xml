<mujoco model="hard-1200014">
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
    <mesh name="obstacle_7" content_type="model/stl" file="obstacle_7.stl"/>
    <mesh name="obstacle_10" content_type="model/stl" file="obstacle_10.stl"/>
    <mesh name="obstacle_18_0" content_type="model/stl" file="obstacle_18_0.stl"/>
    <mesh name="obstacle_18_1" content_type="model/stl" file="obstacle_18_1.stl"/>
    <mesh name="obstacle_18_2" content_type="model/stl" file="obstacle_18_2.stl"/>
    <mesh name="obstacle_19_0" content_type="model/stl" file="obstacle_19_0.stl"/>
    <mesh name="obstacle_19_1" content_type="model/stl" file="obstacle_19_1.stl"/>
    <mesh name="obstacle_20" content_type="model/stl" file="obstacle_20.stl"/>
    <mesh name="obstacle_22_0" content_type="model/stl" file="obstacle_22_0.stl"/>
    <mesh name="obstacle_22_1" content_type="model/stl" file="obstacle_22_1.stl"/>
    <mesh name="obstacle_26_0" content_type="model/stl" file="obstacle_26_0.stl"/>
    <mesh name="obstacle_26_1" content_type="model/stl" file="obstacle_26_1.stl"/>
  </asset>

  <worldbody>
    <geom name="floor" size="10.15 10.15 0.05" type="plane" material="grid"/>
    <geom name="arena_wall_0" class="arena_wall" size="10.15 0.075 0.3" pos="0 -10.075 0.3"/>
    <geom name="arena_wall_1" class="arena_wall" size="0.075 10.15 0.3" pos="10.075 0 0.3"/>
    <geom name="arena_wall_2" class="arena_wall" size="10.15 0.075 0.3" pos="0 10.075 0.3"/>
    <geom name="arena_wall_3" class="arena_wall" size="0.075 10.15 0.3" pos="-10.075 0 0.3"/>
    <geom name="obstacle_0" class="obstacle" size="2.4101 0.075 0.3" pos="-3.6909 7.7213 0.3" quat="0.566371 0 0 0.82415" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_1" class="obstacle" size="2.4106 0.075 0.3" pos="-1.438 1.8547 0.3" quat="0.566371 0 0 0.82415" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_2" class="obstacle" size="2.4285 0.075 0.3" pos="-2.4495 7.7505 0.3" quat="0.839084 0 0 0.544003" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_3" class="obstacle" size="2.8489 0.075 0.3" pos="-5.0909 1.8421 0.3" quat="0.839084 0 0 0.544003" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_4" class="obstacle" size="1.7939 0.075 0.3" pos="-1.4332 8.2038 0.3" quat="0.708624 0 0 0.705586" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_5" class="obstacle" size="3.4323 0.075 0.3" pos="-1.4609 1.7024 0.3" quat="0.708624 0 0 0.705586" type="box" rgba="0.45 0.45 0.5 1"/>
    <geom name="obstacle_6" class="obstacle" size="0.2718 0.3" pos="0.8044 4.308 0.3" type="cylinder"/>
    <geom name="obstacle_7" class="obstacle" pos="4.2073 -2.8184 0" quat="0.869528 0 0 -0.493883" type="mesh" mesh="obstacle_7"/>
    <geom name="obstacle_8" class="obstacle" size="0.7017 0.3" pos="-3.5613 -1.1941 0.3" type="cylinder"/>
    <geom name="obstacle_9" class="obstacle" size="0.7204 0.4122 0.3" pos="5.9013 1.5377 0.3" quat="0.529869 0 0 0.848079" type="box"/>
    <geom name="obstacle_10" class="obstacle" pos="1.6085 -5.3351 0" quat="0.314705 0 0 -0.949189" type="mesh" mesh="obstacle_10"/>
    <geom name="obstacle_11" class="obstacle" size="1.0796 0.7595 0.3" pos="3.0475 2.4141 0.3" quat="0.361006 0 0 -0.932564" type="box"/>
    <geom name="obstacle_12" class="obstacle" size="0.803 0.3" pos="-1.3252 3.9201 0.3" type="cylinder"/>
    <geom name="obstacle_13" class="obstacle" size="0.9103 0.301 0.3" pos="-8.3677 -7.3724 0.3" quat="0.700891 0 0 -0.713268" type="box"/>
    <geom name="obstacle_14" class="obstacle" size="0.3971 0.3" pos="1.1939 -5.9199 0.3" type="cylinder"/>
    <geom name="obstacle_15" class="obstacle" size="0.5279 0.3" pos="2.3466 1.7583 0.3" type="cylinder"/>
    <geom name="obstacle_16" class="obstacle" size="0.4557 0.3" pos="-7.5463 -3.9171 0.3" type="cylinder"/>
    <geom name="obstacle_17" class="obstacle" size="0.3101 0.3" pos="-7.1272 4.1551 0.3" type="cylinder"/>
    <geom name="obstacle_18_0" class="obstacle" pos="-5.5141 2.9178 0" quat="0.87885 0 0 -0.477098" type="mesh" mesh="obstacle_18_0"/>
    <geom name="obstacle_18_1" class="obstacle" pos="-5.5141 2.9178 0" quat="0.87885 0 0 -0.477098" type="mesh" mesh="obstacle_18_1"/>
    <geom name="obstacle_18_2" class="obstacle" pos="-5.5141 2.9178 0" quat="0.87885 0 0 -0.477098" type="mesh" mesh="obstacle_18_2"/>
    <geom name="obstacle_19_0" class="obstacle" pos="-3.8049 -3.7622 0" quat="0.665524 0 0 0.746376" type="mesh" mesh="obstacle_19_0"/>
    <geom name="obstacle_19_1" class="obstacle" pos="-3.8049 -3.7622 0" quat="0.665524 0 0 0.746376" type="mesh" mesh="obstacle_19_1"/>
    <geom name="obstacle_20" class="obstacle" pos="3.6311 -2.1519 0" quat="0.877774 0 0 -0.479074" type="mesh" mesh="obstacle_20"/>
    <geom name="obstacle_21" class="obstacle" size="0.28 0.2594 0.3" pos="6.9697 -4.8651 0.3" quat="0.182272 0 0 -0.983248" type="box"/>
    <geom name="obstacle_22_0" class="obstacle" pos="0.8772 6.9056 0" quat="0.937542 0 0 0.347872" type="mesh" mesh="obstacle_22_0"/>
    <geom name="obstacle_22_1" class="obstacle" pos="0.8772 6.9056 0" quat="0.937542 0 0 0.347872" type="mesh" mesh="obstacle_22_1"/>
    <geom name="obstacle_23" class="obstacle" size="0.9831 0.7737 0.3" pos="1.1201 -7.0197 0.3" quat="0.165679 0 0 0.98618" type="box"/>
    <geom name="obstacle_24" class="obstacle" size="0.8775 0.7853 0.3" pos="-1.9029 2.7098 0.3" quat="0.917956 0 0 0.396682" type="box"/>
    <geom name="obstacle_25" class="obstacle" size="0.3141 0.3" pos="0.6971 6.385 0.3" type="cylinder"/>
    <geom name="obstacle_26_0" class="obstacle" pos="5.2187 -8.0409 0" quat="0.707848 0 0 0.706365" type="mesh" mesh="obstacle_26_0"/>
    <geom name="obstacle_26_1" class="obstacle" pos="5.2187 -8.0409 0" quat="0.707848 0 0 0.706365" type="mesh" mesh="obstacle_26_1"/>
    <geom name="obstacle_27" class="obstacle" size="0.9201 0.2885 0.3" pos="6.2878 7.3069 0.3" quat="0.594502 0 0 -0.804094" type="box"/>
    <geom name="obstacle_28" class="obstacle" size="0.337 0.2494 0.3" pos="-4.2762 -7.131 0.3" quat="0.841199 0 0 0.540726" type="box"/>
    <geom name="obstacle_29" class="obstacle" size="0.7719 0.6398 0.3" pos="-3.652 6.7706 0.3" quat="0.401676 0 0 0.915782" type="box"/>
    <geom name="obstacle_30" class="obstacle" size="0.9457 0.5986 0.3" pos="-4.986 -7.5752 0.3" quat="0.933802 0 0 0.35779" type="box"/>
    <geom name="obstacle_31" class="obstacle" size="0.6382 0.5608 0.3" pos="7.525 4.3517 0.3" quat="0.123828 0 0 -0.992304" type="box"/>
    <geom name="obstacle_32" class="obstacle" size="0.9598 0.3902 0.3" pos="-4.0981 6.5815 0.3" quat="0.344772 0 0 0.938686" type="box"/>
    <geom name="obstacle_33" class="obstacle" size="0.8411 0.5347 0.3" pos="-7.2549 -3.4005 0.3" quat="0.999312 0 0 -0.0370915" type="box"/>
    <geom name="obstacle_34" class="obstacle" size="0.6024 0.5298 0.3" pos="-3.4906 7.413 0.3" quat="0.999431 0 0 -0.0337436" type="box"/>
    <geom name="obstacle_35" class="obstacle" size="0.5401 0.3" pos="0.8138 6.2612 0.3" type="cylinder"/>
    <light name="sun" pos="0 0 10" type="directional"/>
  </worldbody>
</mujoco>
