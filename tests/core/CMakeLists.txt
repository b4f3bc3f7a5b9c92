# tests for core
rbpf_add_test(core_number_text_test NumberText_test.cpp)
