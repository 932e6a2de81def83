"""Drawing a sample as pure data (no bpy): per-sample seeds, the SampleSpec (drape + variant),
the paper's lights, cameras, and the composition of a spec and its drape into a scene description."""
