add_subdirectory(proto)
add_subdirectory(solver)
add_subdirectory(client)
add_subdirectory(bench)
