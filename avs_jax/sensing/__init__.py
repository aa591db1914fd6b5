"""Sensing: the ray-cast camera, the non-detection model and ground-truth detection."""
