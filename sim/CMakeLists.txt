# aspectlab::sim — ODE world, rendering and AprilTag perception; implements core::World.
add_library(aspectlab_sim tag_family.cpp physics_world.cpp scene.cpp renderer.cpp perception.cpp robot.cpp arm_motion.cpp ubot_skills.cpp dexter_skills.cpp camera_skills.cpp skill_registry.cpp skill_memory.cpp visibility.cpp sim_world.cpp image_codec.cpp searchtrack_world.cpp)
add_library(aspectlab::sim ALIAS aspectlab_sim)
target_include_directories(aspectlab_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aspectlab_sim
  PUBLIC aspectlab::core opencv_core
  PRIVATE PkgConfig::ODE apriltag::apriltag apriltag::apriltag-utils opencv_imgproc opencv_calib3d opencv_imgcodecs)
target_compile_options(aspectlab_sim PRIVATE -Wall -Wextra)
