# vfc_core_library(NAME SOURCES ... PUBLIC_HEADERS ... DEPENDS ...): one library of the culling
# core, vfc_NAME, exported as vfc::NAME. Its public headers are include/vfc/NAME/<header> and
# install with it (FILE_SET); internal headers stay beside the sources in src/NAME/.
function(vfc_core_library name)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;PUBLIC_HEADERS;DEPENDS")
    set(target vfc_${name})
    add_library(${target} STATIC ${arg_SOURCES})
    list(TRANSFORM arg_PUBLIC_HEADERS PREPEND ${PROJECT_SOURCE_DIR}/include/vfc/${name}/)
    target_sources(${target} PUBLIC FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}/include
                   FILES ${arg_PUBLIC_HEADERS})
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
    target_compile_features(${target} PUBLIC cxx_std_20)
    target_link_libraries(${target} PUBLIC ${arg_DEPENDS})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
    add_library(vfc::${name} ALIAS ${target})
endfunction()
