# sensepath::dubins — filled by its own issue; an interface target so the layout of DESIGN.md holds.
add_library(sensepath_dubins INTERFACE)
add_library(sensepath::dubins ALIAS sensepath_dubins)
target_link_libraries(sensepath_dubins INTERFACE sensepath::core)
