# sensepath::linkage — filled by its own issue; an interface target so the layout of DESIGN.md holds.
add_library(sensepath_linkage INTERFACE)
add_library(sensepath::linkage ALIAS sensepath_linkage)
target_link_libraries(sensepath_linkage INTERFACE sensepath::core)
