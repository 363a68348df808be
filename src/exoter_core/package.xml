<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exoter_core</name>
  <version>0.1.0</version>
  <description>ROS-free core of the ExoTeR locomotion emulator: rover and terrain configuration,
    pybullet simulation, wheel-soil model (compiled with the drives: one C extension), planners and estimators (plain Python + numpy).
    Also installs the project's data in config/ (rover, terrains, courses, scenarios, tables)
    into share/exoter_core/config; each node package installs its own parameter file.</description>
  <maintainer email="exoter-emulator@example.com">ExoTeR emulator developers</maintainer>
  <license>Apache-2.0</license>

  <!-- the compiled physics step (exoter_core/world/_step_kernel.c, setup.py ext_modules): a C
       compiler and the Python headers -->
  <buildtool_depend>python3-setuptools</buildtool_depend>
  <build_depend>python3-dev</build_depend>

  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- finds share/exoter_core/config in an installed workspace (config.default_config_dir) -->
  <exec_depend>ament_index_python</exec_depend>
  <!-- pybullet: from PyPI (requirements.txt); rosdep key on a ROS machine. -->
  <exec_depend>python3-pybullet</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
