"""Sharing results: playground links, the self-contained report folder and its extras."""
