# One static library per layer; dependencies point one way (see ARCHITECTURE.md):
# core <- neighbor <- contact <- capillary <- drivers <- analysis <- io <- run ; model <- core.
add_subdirectory(core)
add_subdirectory(neighbor)
add_subdirectory(contact)
add_subdirectory(capillary)
add_subdirectory(model)
add_subdirectory(drivers)
add_subdirectory(analysis)
add_subdirectory(io)
add_subdirectory(run)
