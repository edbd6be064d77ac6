# bcse_robot: URDF model, KDL kinematics, Bullet collision checking, safe motion
# and physical grasp simulation. Heavy dependencies stay private (pimpl).
find_package(Bullet REQUIRED)
find_package(assimp REQUIRED)
find_package(TBB REQUIRED)
pkg_check_modules(BCSE_URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(BCSE_KDL REQUIRED IMPORTED_TARGET orocos-kdl)

add_library(bcse_robot SHARED
  src/collision_object.cpp
  src/map_obstacles.cpp
  src/mesh_loader.cpp
  src/urdf_to_kdl.cpp
  src/robot_model.cpp
  src/inverse_kinematics.cpp
  src/reach_bound.cpp
  src/bullet_shapes.cpp
  src/collision_checker.cpp
  src/joint_planner.cpp
  src/safe_arm.cpp
  src/grasp_simulator.cpp
  src/observation_pose.cpp)
add_library(BeyondCSe::robot ALIAS bcse_robot)
target_include_directories(bcse_robot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(bcse_robot SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(bcse_robot
  PUBLIC bcse_sdk
  PRIVATE bcse_core PkgConfig::BCSE_URDFDOM PkgConfig::BCSE_KDL ${BULLET_LIBRARIES} assimp::assimp TBB::tbb)
# The project's own arm model: share/bcse/models, found through bcse::data_file (no path compiled in).
bcse_data(${CMAKE_CURRENT_SOURCE_DIR}/models)

if(BCSE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(BCSE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Installed beside libbcse_core: the bcse CLI and the plugins that use it load it from there.
install(TARGETS bcse_robot LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# Scene solvability checks (needs the world too).
if(TARGET bcse_world)
  add_subdirectory(reach)
endif()
