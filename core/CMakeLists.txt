# core/: one target per folder, each depending only on the folders below it:
#   models (shared physics) <- output (the row schema) <- numerics (integrators)
#   <- quaternion (the Newton-Euler formulation) <- multibody (trees of bodies and links)
#   <- sequence (recovery sequences: events changing a multibody model during a run) ;
#   io (file formats) ; compare (both formulations).
add_subdirectory(models)
add_subdirectory(output)
add_subdirectory(numerics)
add_subdirectory(quaternion)
add_subdirectory(multibody)
add_subdirectory(sequence)
add_subdirectory(io)
# compare runs both formulations, so it follows legacy_euler (added by the top level).
