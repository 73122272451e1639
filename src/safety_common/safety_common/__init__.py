"""Pieces every node of the safety graph shares."""
