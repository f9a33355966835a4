# actsee::core: the world model every stage shares. std + Eigen only, so the
# planner can be embedded in a robot's process (docs/design.md section 2).
actsee_add_library(core SOURCES
  atomic_file.cc
  camera.cc
  catalog.cc
  collision.cc
  error.cc
  footprint.cc
  look_tail.cc
  occlusion.cc
  output_paths.cc
  parallel_for.cc
  progress.cc
  region_occlusion.cc
  random_scene.cc
  rewards.cc
  scene.cc
  shard.cc
  shelf.cc
  PUBLIC Eigen3::Eigen)
# The bare number: core/version.h makes it text.
target_compile_definitions(actsee_core PUBLIC ACTSEE_VERSION=${PROJECT_VERSION})

# YAML loaders for the world's config files and scene files. Kept out of
# actsee::core so that core stays std + Eigen (docs/decisions.md).
add_subdirectory(yaml)

# The installed package's core component (cmake/ActseeInstall.cmake); position
# independent, as every actsee_add_library target, so that a robot's shared
# library (or the Python module) can link the static archive.
if(ACTSEE_INSTALL)
  actsee_install_component(core TARGETS actsee_core HEADER_DIRS core DEPENDENCIES "Eigen3 3.3 NO_MODULE")
endif()
