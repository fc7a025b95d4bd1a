"""Stimuli: turning motion into what participants see.

Will hold projection of joint positions to the screen (camera azimuth, elevation,
perspective), point-light and stick-figure displays, the manipulations used in
biological-motion research (inversion, scrambling, limited lifetime, masks), a fast 2-D
raster renderer, a pyrender 3-D renderer, video output, and stimulus sets with their
manifests. It reads from :mod:`motion_core` and never imports PsychoPy.
"""
