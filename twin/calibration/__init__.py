"""Calibration of the wrist D435: where it sits on the flange (hand-eye) and its intrinsics.

``twin calibrate hand-eye`` moves the arm through views of a ChArUco board
(:mod:`twin.calibration.tour`), detects the board in each (:mod:`twin.calibration.board`)
and solves the camera's pose in the flange frame (:mod:`twin.calibration.solve`); in the
twin (:mod:`twin.calibration.sim`) the board is drawn on the table and the answer is
compared with the twin's own mount; on the real cell (:mod:`twin.calibration.real`) every
move goes through the same gates as ``twin run --real``.
"""
