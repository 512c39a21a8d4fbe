"""Perception: wrist D435 images -> the twin's object representation (SPEC Scene).

camera (intrinsics, pixel <-> T), render (simulated D435), realsense (live D435 capture),
softcam (a software D435 for tests), measure (plane, boxes), segment (DepthSegmenter,
SamSegmenter), support (what rests on what), label (TwinLabeller, ClipLabeller), merged
and partial (touching and partly seen objects), observe.
"""
