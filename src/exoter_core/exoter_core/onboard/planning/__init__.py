"""Onboard planning: the gaits (normal driving, wheel walking), steering, path following and
the onboard pose estimate they steer by."""
