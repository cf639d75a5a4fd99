add_library(pendular_neighbor STATIC
  cell_grid.cpp
  brute_force.cpp
  contact_table.cpp
  neighbor_list.cpp
  periodic_pairs.cpp
)
target_link_libraries(pendular_neighbor PUBLIC pendular_core)
pendular_warnings(pendular_neighbor)
