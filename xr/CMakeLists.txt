# The xr layer (see DESIGN.md); its code arrives with its issue.
add_library(xr INTERFACE)
add_library(calvaria::xr ALIAS xr)
target_link_libraries(xr INTERFACE calvaria::renderer calvaria::interaction)
