# core/: one target per folder, each depending only on the folders above it in this list
# (docs/architecture.md, "Dependencies"; scripts/check_layers.py checks every include):
#   models (shared physics) <- output (the row schema), numerics (integrators)
#   <- multibody (the Newton-Euler engine: trees of bodies and links, the 1974 pair's laws)
#   <- sequence (recovery sequences: events changing a multibody model; the one run loop)
#   <- quaternion (the 1974 pair on that engine: model from a Case, run, rows, Jacobians)
#   <- io (file formats); compare (both formulations) and the rest follow legacy_euler.
add_subdirectory(models)
add_subdirectory(output)
add_subdirectory(numerics)
add_subdirectory(multibody)
add_subdirectory(sequence)
add_subdirectory(quaternion)
add_subdirectory(io)
# compare runs both formulations, so it follows legacy_euler (added by the top level).
