"""The options of a reading that both the command line and the debuggers' settings take.

name -> (default, one-line documentation).  ``python3 -m matrix_decompose``
shows them as ``--NAME``; the debuggers' settings add their own.
"""

READING_OPTIONS = {
    "order": ("xyz", "Euler convention of the rotation: xyz (default, extrinsic) ... ZYX; "
                     "lowercase extrinsic, uppercase intrinsic, all 24."),
    "angles": ("smallest", "Which of the two equivalent Euler triples to show: smallest (the "
                           "smaller sum of absolute angles: a turn about one axis reads as that "
                           "angle) or classic (middle angle in [-90, 90], proper Euler [0, 180])."),
    "precision": (6, "Significant digits in summaries, 1 to 17 (float32 data prints at most 6)."),
    "ascii": (False, "Write 'deg' instead of the degree sign."),
    "depth": ("auto", "Clip-space depth range assumed for perspective matrices: auto (by type: "
                      "d3d for Direct3D, DirectXMath, Unreal and Irrlicht, else gl), gl "
                      "([-1, 1]) or d3d ([0, 1], also Vulkan)."),
}
