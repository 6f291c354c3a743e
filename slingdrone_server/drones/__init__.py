"""Drone links: interchangeable backends behind :class:`~.base.DroneLink`."""
