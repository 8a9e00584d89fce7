# The interaction layer (see DESIGN.md); its code arrives with its issue.
add_library(interaction INTERFACE)
add_library(calvaria::interaction ALIAS interaction)
target_link_libraries(interaction INTERFACE calvaria::planning)
