# Headless capture. GL-free: the background frame writer, timing distributions, image comparison.
find_package(nlohmann_json 3 CONFIG REQUIRED)
vfc_gtest(SOURCES capture_report_test.cpp frame_writer_test.cpp LIBRARIES vfc_headless TIMEOUT 300)
# With a GL context: the capture driven in-process (result files, references, templates,
# statistics) and the default view of an imported part.
vfc_gtest(PART gl GL SOURCES capture_test.cpp default_view_test.cpp
          LIBRARIES vfc_headless vfc_export vfc_gl vfc_test_scene nlohmann_json::nlohmann_json TIMEOUT 300)

# The command line: bad inputs exit 2 with one line on stderr, before any frame is rendered.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/work)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/work/not-a-folder "x")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/work/malformed.csv "t,px,py,pz,qx,qy,qz,qw\n0,1,2,3\n")
function(vfc_bad_input what stderr_regex)
    vfc_expect_cli(${what} RC 2 STDERR "${stderr_regex}" LABELS gl ARGS factory --headless ${ARGN})
endfunction()
vfc_bad_input(bad_resolution "^vfcview: --resolution must be WxH.*, not '12x' " --resolution 12x)
vfc_bad_input(zero_resolution "^vfcview: --resolution must be WxH.*, not '0x10' " --resolution 0x10)
vfc_bad_input(unknown_culler "^vfcview: unknown culler 'nope'" --culler nope)
vfc_bad_input(unknown_culler_option "^vfcview: culler 'vfc-aabb': .*zz" --culler vfc-aabb:zz)
vfc_bad_input(unknown_occluder "^vfcview: unknown occluder 'nope' \\(see --list-occluders\\)" --occlusion nope)
vfc_bad_input(unknown_occluder_option "^vfcview: occluder 'hiz': unknown option 'zz' \\(one of: cpu gpu\\)"
              --occlusion hiz:zz)
vfc_bad_input(occluders_share_output "^vfcview: --output .* needs an \\{occlusion\\} placeholder"
              --occlusion none --occlusion hiz --output f{frame}.png)
vfc_bad_input(unknown_submit "^vfcview: --submit must be auto, indirect, per-leaf or gpu, not 'batched'"
              --submit batched)
vfc_bad_input(unknown_backend "^vfcview: --backend must be auto, osmesa or egl, not 'vulkan'" --backend vulkan)
vfc_bad_input(rebuilt_of_builtin "^vfcview: builtin:factory: no rebuilt hierarchy to cull" --hierarchy rebuilt)
vfc_bad_input(missing_path "^vfcview: .*no-such-path\\.csv" --camera-path no-such-path.csv)
vfc_bad_input(malformed_path "^vfcview: .*malformed\\.csv:2" --camera-path malformed.csv)
vfc_bad_input(unwritable_output "^vfcview: cannot .*not-a-folder" --output not-a-folder/{frame}.png)
vfc_bad_input(unwritable_timings "^vfcview: cannot .*not-a-folder" --timings not-a-folder/t.csv)

# An old context (Mesa's version override): GL 3.3, the floor, runs every occluder exactly and
# refuses by name what needs GL 4.3; below 3.3 the capture is refused with one line.
vfc_cli_test(old_context LABELS gl TIMEOUT 300
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/old_context_test.sh $<TARGET_FILE:vfcview> ${CMAKE_CURRENT_BINARY_DIR}/old_context)
set(gl33 MESA_GL_VERSION_OVERRIDE=3.3 MESA_GLSL_VERSION_OVERRIDE=330)
vfc_expect_cli(gl33_refuses_indirect RC 2 LABELS gl ENV ${gl33}
               STDERR "^vfcview: --submit indirect: needs GL 4.3 \\(multi-draw indirect, storage buffers\\). the context is GL 3\\.3$"
               ARGS factory --headless --backend osmesa --submit indirect)
vfc_expect_cli(gl33_refuses_gpu_culling RC 2 LABELS gl ENV ${gl33}
               STDERR "^vfcview: --submit gpu: needs GL 4.3" ARGS factory --headless --backend osmesa --submit gpu)
vfc_expect_cli(gl31_refused RC 2 LABELS gl ENV MESA_GL_VERSION_OVERRIDE=3.1
               STDERR "^vfcview: osmesa: OSMesaCreateContextAttribs refused every core context from 4\\.6 down to 3\\.3$"
               ARGS factory --headless --backend osmesa)
# A GLSL override below 3.30 crashes OSMesa while it makes a context: refused by name before.
# Mesa reads the leading digits ("120abc" is 120).
foreach(backend osmesa egl auto)
    vfc_expect_cli(glsl_override_refused_${backend} RC 2 LABELS gl ENV MESA_GLSL_VERSION_OVERRIDE=120abc
                   STDERR "^vfcview: MESA_GLSL_VERSION_OVERRIDE=120 caps GLSL below 330, the least vfcview's shaders need .*: unset it$"
                   ARGS cell --headless --backend ${backend} --frames 1)
endforeach()
vfc_expect_cli(glsl_override_330_runs RC 0 LABELS gl ENV MESA_GLSL_VERSION_OVERRIDE=330
               ARGS cell --headless --frames 1 --quiet)

# Faults part-way through a capture: SIGKILL leaves only complete files under final names; a
# vanished output folder stops it with one line and keeps the timings of the frames rendered.
vfc_cli_test(faults LABELS gl TIMEOUT 300
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/faults_test.sh $<TARGET_FILE:vfcview> ${CMAKE_CURRENT_BINARY_DIR}/faults)

# A camera path that changes while it is read: one line and exit 2 (the change comes from a
# preloaded read(2): not in the sanitizer tree, whose runtime must be the first library loaded).
add_library(vfc_append_on_read MODULE ${VFC_TESTS_DIR}/tools/append_on_read.c)
target_link_libraries(vfc_append_on_read PRIVATE ${CMAKE_DL_LIBS})
vfc_cli_test(path_changes_while_read LABELS gl nosan TIMEOUT 120
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/path_changes_test.sh $<TARGET_FILE:vfcview>
                     $<TARGET_FILE:vfc_append_on_read> ${CMAKE_CURRENT_BINARY_DIR}/path-changes)

# No arguments and no display: a headless capture of the default scene that says so.
vfc_expect_cli(no_display_default_capture RC 0 LABELS gl
               STDOUT "no display found. rendered a headless capture of 'factory' to out/vfcview-default\\.png")
# --hud draws the overlay into frames; without it frames show the scene only.
vfc_cli_test(hud LABELS gl TIMEOUT 300
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/hud_test.sh $<TARGET_FILE:vfcview> ${CMAKE_CURRENT_BINARY_DIR}/hud)

# Image tests (tests/CMakeLists.txt, vfc_image_test). The paper's culler and two baselines on the
# factory, with the timings and summary of the capture.
vfc_image_test(NAME factory_cullers_agree SCENE factory CULLERS vfc-aabb:all clip-aabb vfc-sphere:all vfc-obb:pc,mask
               OCCLUSION hiz:cpu chc++ chc++:owners
               FRAMES 6 SEED 3 RESOLUTION 320x180)
# The same with the robots, forklifts and conveyor loads moving (--animate): every submission, the
# cullers told what moved, the occluders behind them, all of them none's frames, which differ from
# the scene's at rest.
vfc_image_test(NAME factory_animated_agree SCENE factory
               CULLERS vfc-aabb:all simd-aabb frontier-aabb vfc-obb:pc,mask,tr wide8-aabb simd-aabb-mt
               OCCLUSION hiz:cpu hiz:gpu chc++ chc++:owners FRAMES 6 SEED 3 RESOLUTION 320x180 ANIMATE)
vfc_image_test(NAME cell_animated_agree SCENE cell CULLERS vfc-aabb:all frontier-aabb vfc-sphere:all
               OCCLUSION hiz:cpu chc++ chc++:owners FRAMES 6 SEED 3 RESOLUTION 320x180 ANIMATE)
# Every culler configuration on every factory case, and the committed baseline frames. Slow under
# the sanitizers and adds nothing there (the capture path is covered above): nosan. A frame renders
# every configuration (about 25 s on 2 idle cores): its timeout, a guard against a hang, leaves room
# for a busy machine.
vfc_image_test(NAME factory_all_cullers_agree SCENE factory CULLERS all REFERENCE baselines/factory.png
               THRESHOLD 0.001 FRAME_TIMEOUT 300 OCCLUSION hiz:cpu hiz:gpu chc++ chc++:owners LABELS nosan TIMEOUT 900)
vfc_image_test(NAME cell_all_cullers_agree SCENE cell CULLERS all REFERENCE baselines/cell.png
               THRESHOLD 0.001 FRAME_TIMEOUT 300 OCCLUSION hiz:cpu hiz:gpu chc++ chc++:owners LABELS nosan TIMEOUT 900)
vfc_image_test(NAME shopfloor_all_cullers_agree SCENE shopfloor CULLERS all REFERENCE baselines/shopfloor.png
               THRESHOLD 0.001 FRAME_TIMEOUT 300 OCCLUSION hiz:cpu hiz:gpu chc++ chc++:owners LABELS nosan TIMEOUT 900)
# The million-node city the same way, on 2 frames: minutes on software GL, so a soak test.
vfc_image_test(NAME city_all_cullers_agree SCENE city CULLERS all REFERENCE baselines/city.png
               THRESHOLD 0.001 FRAMES 2 FRAME_TIMEOUT 1200 OCCLUSION hiz:cpu hiz:gpu chc++ chc++:owners LABELS nosan soak TIMEOUT 7200)
# Occlusion on the city in the default run: three frames of a street walk behind two cullers.
vfc_image_test(NAME city_occluders_agree SCENE city CULLERS simd-aabb vfc-aabb:all FRAMES 3 FRAME_TIMEOUT 600
               OCCLUSION hiz hiz:cpu hiz:gpu chc++ chc++:owners LABELS nosan TIMEOUT 1200)
