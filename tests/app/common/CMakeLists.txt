# What every command shares: output file templates.
vfc_gtest(SOURCES output_template_test.cpp LIBRARIES vfc_app_common TIMEOUT 300)
