# core/: one target per folder, each depending only on the folders below it:
#   models (shared physics) <- output (the row schema) <- numerics (integrators)
#   <- multibody (the Newton-Euler engine: trees of bodies and links, the 1974 pair's laws)
#   <- quaternion (the 1974 pair on that engine: model from a Case, run loop, Jacobians)
#   <- sequence (recovery sequences: events changing a multibody model during a run) ;
#   io (file formats) ; compare (both formulations).
add_subdirectory(models)
add_subdirectory(output)
add_subdirectory(numerics)
add_subdirectory(multibody)
add_subdirectory(quaternion)
add_subdirectory(sequence)   # the recovery sequence: events over multibody models
add_subdirectory(io)
# compare runs both formulations, so it follows legacy_euler (added by the top level).
