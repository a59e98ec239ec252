<robot name="cube_arm">
 <link name="base"/>
 <link name="arm"><collision><origin xyz="0.3 0 0" rpy="0.2 0.1 0"/><geometry><mesh filename="cube.obj"/></geometry></collision></link>
 <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
</robot>