"""Readers of robot-episode layouts (Bridge V2 raw, CALVIN, AVDC's released data, generic npz/HDF5 + mapping).

Each layout module has `list_episodes(input_dir, options) -> Listing`: the sorted inputs (a `Source` per episode,
a `Skipped` per problem found while listing), a picklable `read(source) -> Episode` for reader processes, and the
layout's frame rate. Readers return raw episodes (native image sizes); `episode.conform` fits them to the dataset.
These modules must not import LeRobot (reader processes import them).
"""

from dataset_tools.layouts import avdc, bridge, calvin, generic
from dataset_tools.layouts.base import LayoutOptions, ListEpisodes, Listing

LAYOUTS: dict[str, ListEpisodes] = {"bridge": bridge.list_episodes, "calvin": calvin.list_episodes,
                                    "avdc": avdc.list_episodes, "generic": generic.list_episodes}

__all__ = ["LAYOUTS", "LayoutOptions", "Listing"]
