import math

import numpy as np

from cloth_render.sample import camera as cam


def test_place_frames_the_sphere_at_the_requested_fill():
    spec = cam.CameraSpec(azimuth_deg=30.0, elevation_deg=10.0, focal_mm=50.0, fill=0.8, framing="body")
    centre, radius = np.array([0.1, -0.2, 0.9]), 0.5
    eye, rot = cam.place(spec, centre, radius)
    np.testing.assert_allclose(rot.T @ rot, np.eye(3), atol=1e-12)
    # the camera looks at the centre: it projects to the image centre
    xy, depth = cam.project(centre[None], eye, rot, spec.focal_mm, 100)
    np.testing.assert_allclose(xy[0], [50, 50], atol=1e-9)
    # the sphere's angular radius is `fill` of the half field of view (in tangent)
    dist = np.linalg.norm(eye - centre)
    assert math.isclose(math.tan(math.asin(radius / dist)), spec.fill * math.tan(cam.half_fov(50.0)), rel_tol=1e-9)
    # azimuth 0 is in front of the avatar (-Y), and positive azimuth moves towards +X
    front, _ = cam.place(cam.CameraSpec(0.0, 0.0, 50.0, 0.8, "body"), np.zeros(3), 1.0)
    assert front[1] < 0 and abs(front[0]) < 1e-9 and eye[0] > centre[0]


def test_look_at_keeps_the_horizon_level():
    eye = np.array([2.0, -3.0, 1.5])
    rot = cam.look_at(eye, np.zeros(3))
    right = rot[:, 0]
    assert abs(right[2]) < 1e-12            # camera x axis horizontal
    assert rot[:, 1][2] > 0                 # camera up points up
