# Modules, dependencies one way:
# io (files), diag -> card -> namelist -> deck -> numeric -> {tape, listing, json,
# hunt/continuation} -> hunt -> cli
# model (the segments' plain inputs and faults) sits below both deck and numeric.
# archive (listing reader, compare, fix) needs only deck and io; cli uses it.
add_subdirectory(io)
add_subdirectory(model)
add_subdirectory(diag)
add_subdirectory(card)
add_subdirectory(namelist)
add_subdirectory(deck)
add_subdirectory(archive)
add_subdirectory(numeric)
add_subdirectory(tape)
add_subdirectory(listing)
add_subdirectory(json)
add_subdirectory(hunt/continuation)
add_subdirectory(hunt)
add_subdirectory(cli)
