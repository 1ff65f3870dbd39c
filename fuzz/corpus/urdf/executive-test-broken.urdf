This is not a URDF: the tests' arm_names callback rejects it.
