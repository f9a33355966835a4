# actsee::core_yaml: strict loaders of the world's YAML files (yaml-cpp).
add_library(actsee_core_yaml yaml_fields.cc world_files.cc)
add_library(actsee::core_yaml ALIAS actsee_core_yaml)
target_link_libraries(actsee_core_yaml PUBLIC actsee::core yaml-cpp)
actsee_set_warnings(actsee_core_yaml)
