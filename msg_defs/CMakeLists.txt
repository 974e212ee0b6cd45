cmake_minimum_required(VERSION 3.8)
project(icepowertrain_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(builtin_interfaces REQUIRED)

# Every interface of the package, one per line. To add a message, put the
# .msg file in msg/ and add one line here (kept explicit rather than globbed
# so that cmake re-runs, and reviewers see, every interface change).
# test/test_foundation_layout.py fails if msg/ and this list disagree.
set(msg_files
  "msg/ActuatorVoltages.msg"
  "msg/ClutchCommand.msg"
  "msg/DcvCommand.msg"
  "msg/DriverInput.msg"
  "msg/GearStatus.msg"
  "msg/PlantState.msg"
  "msg/TccCommand.msg"
  "msg/ThrottleCommand.msg"
)

rosidl_generate_interfaces(${PROJECT_NAME}
  ${msg_files}
  DEPENDENCIES std_msgs builtin_interfaces
)

ament_export_dependencies(rosidl_default_runtime)

ament_package()
