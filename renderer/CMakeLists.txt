# The renderer layer (see DESIGN.md); its code arrives with its issue.
add_library(renderer INTERFACE)
add_library(calvaria::renderer ALIAS renderer)
add_dependencies(renderer calvaria_shaders)
