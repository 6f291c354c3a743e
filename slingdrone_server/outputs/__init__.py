"""Outputs: viewer (viser), feed (rosbridge v2 JSON WebSocket), recorder (MCAP)."""
