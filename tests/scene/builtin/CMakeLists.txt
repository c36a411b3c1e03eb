# The built-in scenes.
vfc_gtest(SOURCES builtin_scenes_test.cpp LIBRARIES vfc_builtin)
# Their animation (--animate) and the hierarchy refit that follows it.
vfc_gtest(PART animation SOURCES animation_test.cpp LIBRARIES vfc_builtin)
# The scaling study's generated scenes, at small sizes.
vfc_gtest(PART scaling SOURCES scaling_scenes_test.cpp LIBRARIES vfc_builtin)

# The million-node city: ~2 s in Release, ~40 s under ASan, where it runs only with -L soak.
if(VFC_SANITIZE)
    set(city_labels soak)
endif()
vfc_gtest(PART city SOURCES city_scene_test.cpp LIBRARIES vfc_builtin LABELS ${city_labels})
