# What every command shares: output file templates, and writing result files.
vfc_gtest(SOURCES output_template_test.cpp atomic_file_test.cpp LIBRARIES vfc_app_common TIMEOUT 300)
