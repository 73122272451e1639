"""Offline tooling of the hazard detector: labelled renders, detect-eval and YOLO training.

None of it runs on the robot: it renders the MuJoCo scenes (safety_sim) and scores or trains
the on-robot detector (hazard_detector) against them.
"""
