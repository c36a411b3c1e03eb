# `vfcview bench`: the paper's tables on this machine (culling only, no GL), and --frames-rendered
# (headless rendered frames per culler x occluder, which needs the capture's GL pieces).
find_package(nlohmann_json 3 CONFIG REQUIRED)
add_library(vfc_bench_cmd STATIC
    animation_bench.cpp
    animation_report.cpp
    bench_options.cpp
    bench_plan.cpp
    bench_report.cpp
    bench_runner.cpp
    bench_stats.cpp
    cmd_bench.cpp
    frame_bench_plan.cpp
    frame_bench_report.cpp
    frame_bench_runner.cpp
    paper_figures.cpp
    scaling_bench.cpp
    scaling_report.cpp
    svg_plot.cpp)
target_include_directories(vfc_bench_cmd PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(vfc_bench_cmd PUBLIC vfc_cull vfc_camera vfc_scene_loader vfc_app_common vfc_headless vfc_gl vfc_occlusion PRIVATE vfc_cli nlohmann_json::nlohmann_json)
