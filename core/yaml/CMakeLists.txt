# actsee::core_yaml: strict loaders of the world's YAML files (yaml-cpp).
actsee_add_library(core_yaml SOURCES yaml_fields.cc world_files.cc PUBLIC actsee::core yaml-cpp)
