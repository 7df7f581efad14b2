# The Box2D navigation simulator (R2R / VLN-CE mirror).
find_package(box2d REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json REQUIRED)

add_library(anyact_planar_nav
  floor_plan.cc world.cc walkers.cc camera.cc map_view.cc geodesic.cc expert.cc instruction_grammar.cc route.cc episodes.cc episode_io.cc evaluate.cc instructions.cc metrics.cc nav_episodes.cc nav_environment.cc pursuit_expert.cc)
target_include_directories(anyact_planar_nav PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(anyact_planar_nav PUBLIC anyact_core box2d::box2d PRIVATE ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
anyact_warnings(anyact_planar_nav)
