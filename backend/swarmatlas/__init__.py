"""SwarmAtlas: discover the emergent behaviours of heterogeneous computation-free swarms."""

__version__ = "0.1.0"
