"""Readers of robot-episode layouts: Bridge V2 raw recordings, BridgeData's numpy format (AVDC's Bridge data), CALVIN,
AVDC's released Meta-World and iTHOR data, RLDS (Open-X-Embodiment's TFRecord shards, read without TensorFlow), and a
generic npz/HDF5 + mapping layout.

Each layout module has `list_episodes(input_dir, options) -> Listing`: the sorted inputs (a `Source` per episode,
a `Skipped` per problem found while listing), a picklable `read(source) -> Episode` for reader processes, and the
layout's frame rate. A tree without the layout's shape is refused with a message that says what was expected (and
which layout it looks like). Readers return raw episodes (native image sizes); `episode.conform` fits them to the
dataset. These modules must not import LeRobot (reader processes import them).
"""

from dataset_tools.layouts import avdc, avdc_thor, bridge, bridge_numpy, calvin, generic, rlds
from dataset_tools.layouts.base import LayoutOptions, ListEpisodes, Listing

LAYOUTS: dict[str, ListEpisodes] = {"bridge": bridge.list_episodes, "bridge-numpy": bridge_numpy.list_episodes,
                                    "calvin": calvin.list_episodes, "avdc": avdc.list_episodes,
                                    "avdc-thor": avdc_thor.list_episodes, "generic": generic.list_episodes,
                                    "rlds": rlds.list_episodes}

__all__ = ["LAYOUTS", "LayoutOptions", "Listing"]
