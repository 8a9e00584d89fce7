# What the renderer draws: a plain-data Scene (meshes, transforms, materials, overlays), its bounds
# and the orbit camera that looks at it. GLM only: nothing of planning, surgery or the GPU.
find_package(glm REQUIRED)
add_library(scene src/camera.cpp src/colour_map.cpp)
add_library(calvaria::scene ALIAS scene)
target_include_directories(scene PUBLIC include)
target_link_libraries(scene PUBLIC glm::glm PRIVATE calvaria_options)
