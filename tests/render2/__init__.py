"""A second, independent RGB-D renderer for tests (issue #14, item 3).

Triangle meshes (a mitred pipe tube with posts, a displaced height-field ground with slope,
bumps, ruts and a ditch, vehicles / people / baits built from boxes, cylinders and spheres)
ray-cast with Open3D's ``RaycastingScene``; its own camera profiles (:mod:`.camera`), noise
pass in disparity (:mod:`.noise`), shading and labels (:mod:`.labels`). It shares no code with
``onboard.sim``: the detectors are scored on images their author's renderer did not make.

    python -m tests.render2 record --seed S --out DIR [--flight KIND] [--frames N] [--profile kinect|d435|xtion-qvga]
"""
