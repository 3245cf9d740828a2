"""Open a run in ``swarmsim``: our world as a swarmsim world file, and swarmsim's run of it.

- :mod:`.world` writes the file (standard library only: the default install exports);
- :mod:`.run` loads and runs a file in swarmsim itself, headless (the ``swarmsim`` extra);
- :mod:`.compare` measures swarmsim's run with our features.

docs/swarmsim.md has the mapping and where the two simulators differ.
"""

from swarmatlas.swarmsim_export.world import (
    FORMATS,
    SWARMSIM_VERSION,
    dump_world,
    file_name,
    world_config,
)

__all__ = ["FORMATS", "SWARMSIM_VERSION", "dump_world", "file_name", "world_config"]
