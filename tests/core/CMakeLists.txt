# tests for core
rbpf_add_test(core_number_text_test NumberText_test.cpp)
rbpf_add_test(core_yaml_file_test YamlFile_test.cpp)
rbpf_add_test(core_config_value_test ConfigValue_test.cpp)
