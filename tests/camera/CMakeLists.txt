# Controllers, path generators, path files and sampling, and the default viewpoint.
vfc_gtest(SOURCES controller_test.cpp default_viewpoint_test.cpp path_generator_test.cpp path_io_test.cpp whole_file_test.cpp
                  path_sampling_test.cpp
          LIBRARIES vfc_camera vfc_test_scene)
