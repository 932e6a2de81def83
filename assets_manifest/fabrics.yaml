# Fabric presets -> Blender cloth parameters (cloth_render/garments/fabrics.py reads this).
#
# gsm: areal weight, g/m² (typical retail values). Blender's cloth "mass" is per vertex;
#   it is set from gsm so a garment weighs the same at any mesh resolution, times
#   `mass_scale`: Blender's solver is tuned for preset vertex masses (0.3 kg) far above real
#   ones; with real masses air damping dominates and cloth floats (measured). 3000 gives
#   ~0.25 kg a vertex for jersey at 2.5 cm edges.
# tension / compression / shear / bending: Blender stiffnesses (its presets: cotton
#   15/15/15/0.5, denim 40/40/40/10, silk 5/5/5/0.05, leather 80/80/80/150).
# damping: tension/compression/shear damping; bending_damping; air: air damping.
# friction: against the body; self_friction: cloth against cloth.
# thickness_mm: rendered thickness (the garment's shell; the simulated cloth is a sheet), typical
#   of the fabric: chiffon and silk a few tenths of a mm, shirtings ~1, denim and suiting 1.5,
#   knits and fleece 2.5-3.
# Light fabrics keep a cotton-like tension: their drape comes from low weight and bending
# (at Blender's silk preset tension of 5, chiffon sleeves collapsed into the bodice).
# Even so, silk and chiffon (friction 2) let long sleeves slide off an A-pose arm: the
# templates keep them for skirts and dresses (cloth_render/garments/templates/*.FABRICS).
mass_scale: 150
fabrics:
  cotton_jersey:   {gsm: 160, tension: 15, compression: 15, shear: 8,  bending: 0.02,  damping: 5,  bending_damping: 0.5, air: 1.0, friction: 5,  self_friction: 5, thickness_mm: 1.0}
  cotton_poplin:   {gsm: 120, tension: 25, compression: 25, shear: 20, bending: 0.04,  damping: 5,  bending_damping: 0.5, air: 1.0, friction: 5,  self_friction: 5, thickness_mm: 0.8}
  denim:           {gsm: 380, tension: 40, compression: 40, shear: 40, bending: 0.4,  damping: 25, bending_damping: 0.5, air: 1.0, friction: 8,  self_friction: 8, thickness_mm: 1.5}
  silk:            {gsm: 60,  tension: 15, compression: 15, shear: 8,  bending: 0.0025, damping: 2,  bending_damping: 0.2, air: 1.5, friction: 2,  self_friction: 2, thickness_mm: 0.4}
  wool_suiting:    {gsm: 280, tension: 35, compression: 35, shear: 30, bending: 0.15,  damping: 15, bending_damping: 0.5, air: 1.0, friction: 6,  self_friction: 6, thickness_mm: 1.5}
  wool_knit:       {gsm: 300, tension: 10, compression: 10, shear: 6,  bending: 0.075,  damping: 10, bending_damping: 0.5, air: 1.0, friction: 8,  self_friction: 8, thickness_mm: 2.5}
  fleece:          {gsm: 320, tension: 12, compression: 12, shear: 8,  bending: 0.1,  damping: 10, bending_damping: 0.5, air: 1.0, friction: 8,  self_friction: 8, thickness_mm: 3.0}
  linen:           {gsm: 180, tension: 30, compression: 30, shear: 25, bending: 0.075,  damping: 8,  bending_damping: 0.5, air: 1.0, friction: 5,  self_friction: 5, thickness_mm: 1.0}
  chiffon:         {gsm: 50,  tension: 12, compression: 12, shear: 6,  bending: 0.0015, damping: 2,  bending_damping: 0.1, air: 2.0, friction: 2,  self_friction: 2, thickness_mm: 0.3}
  leather:         {gsm: 600, tension: 80, compression: 80, shear: 60, bending: 1,   damping: 25, bending_damping: 1.0, air: 1.0, friction: 10, self_friction: 10, thickness_mm: 1.5}
