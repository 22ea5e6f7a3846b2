"""The fixtures of types read by their structure, shared by the GDB and LLDB tests."""

# each fixture -> the values in it that only look like transforms
LOOK_ALIKES = {
    "structures.cpp": ["plain_ints", "plain_numbers", "plain_axis_angle", "plain_parameters",
                       "plain_named"],
    "composites.cpp": ["plain_body", "plain_camera", "plain_ints", "plain_raw", "plain_mixed",
                       "plain_zero_pose", "plain_sheared", "plain_unrotated", "plain_skewed2d"],
    # named like raylib's types, with other bodies (the catalog entry steps aside)
    "named_like_raylib.cpp": [],
}
