# An out-of-tree consumer of the installed actsee package (docs/embedding.md):
# a robot's loop around the embedded planner, linking actsee::planner alone.
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-embed
cmake_minimum_required(VERSION 3.22)
project(actsee_embed_example LANGUAGES CXX)

find_package(actsee 0.2 CONFIG REQUIRED COMPONENTS planner)

add_executable(robot_loop robot_loop.cc)
target_compile_features(robot_loop PRIVATE cxx_std_17)
target_link_libraries(robot_loop PRIVATE actsee::planner)
