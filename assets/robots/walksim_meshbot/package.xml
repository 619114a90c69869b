<?xml version="1.0"?>
<package format="3">
  <name>walksim_meshbot</name>
  <version>1.0.0</version>
  <description>A walksim test robot as published robots come: package:// meshes (DAE visuals, STL
    collision), mimic finger joints, light hands, narrow soles, the hip yaw after the hip pitch.</description>
  <maintainer email="walksim@example.org">walksim</maintainer>
  <license>MIT</license>
</package>
