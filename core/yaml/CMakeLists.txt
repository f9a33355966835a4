# actsee::core_yaml: strict loaders of the world's YAML files (yaml-cpp).
actsee_add_library(core_yaml SOURCES yaml_fields.cc world_files.cc rewards_file.cc PUBLIC actsee::core yaml-cpp)
if(ACTSEE_INSTALL)
  actsee_install_component(yaml TARGETS actsee_core_yaml HEADER_DIRS core/yaml REQUIRES core DEPENDENCIES yaml-cpp)
endif()
