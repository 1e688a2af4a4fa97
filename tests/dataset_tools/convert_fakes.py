"""Tiny converter inputs in the released file layouts and pickle shapes: rendered videos, Bridge raw recordings
(release layout and flat folders), BridgeData numpy files, CALVIN splits, AVDC's Meta-World and iTHOR trees, npz /
HDF5. Only the frame sizes are smaller than the real ones.

Frame t of every fake is a flat colour chosen by `colour(t, seed)`, distinct between frames, so a lossy codec
keeps each frame recognisable: `frame_ids` maps decoded frames back to t.
"""

import pickle
from pathlib import Path

import av
import cv2
import h5py
import numpy as np
from py2_pickle import py2_pickle

CODECS = {".mp4": ("mpeg4", "yuv420p"), ".webm": ("libvpx", "yuv420p"), ".avi": ("mjpeg", "yuvj420p"),
          ".mov": ("libx264", "yuv420p"), ".gif": ("gif", "rgb8")}


def colour(t: int, seed: int = 0) -> np.ndarray:
    """The RGB colour (uint8, shape (3,)) of frame t: 12 well separated levels per channel."""
    index = t + 7 * seed
    return np.array([20 + 18 * (index % 12), 20 + 18 * ((index // 12) % 12), 200 - 12 * (index % 7)], np.uint8)


def frames(count: int, height: int = 16, width: int = 16, seed: int = 0) -> np.ndarray:
    """(count, height, width, 3) uint8 flat-colour frames."""
    return np.stack([np.broadcast_to(colour(t, seed), (height, width, 3)) for t in range(count)]).copy()


def frame_ids(decoded: np.ndarray, count: int, seed: int = 0) -> list[int]:
    """For every decoded frame (T, H, W, 3) or (T, 3, H, W) in [0, 255], the t whose colour it has."""
    if decoded.shape[1] == 3 and decoded.shape[-1] != 3:
        decoded = decoded.transpose(0, 2, 3, 1)
    means = decoded.reshape(len(decoded), -1, 3).mean(axis=1)
    palette = np.stack([colour(t, seed) for t in range(count)]).astype(np.float64)
    return [int(np.argmin(np.abs(palette - m).sum(axis=1))) for m in means]


def write_video(path: Path, images: np.ndarray, fps: int = 10) -> Path:
    """Encode (T, H, W, 3) uint8 frames with PyAV in the container its suffix names."""
    codec, pix_fmt = CODECS[path.suffix]
    path.parent.mkdir(parents=True, exist_ok=True)
    with av.open(str(path), "w") as container:
        stream = container.add_stream(codec, rate=fps)
        stream.height, stream.width, stream.pix_fmt = images.shape[1], images.shape[2], pix_fmt
        for image in images:
            container.mux(stream.encode(av.VideoFrame.from_ndarray(np.ascontiguousarray(image), format="rgb24")))
        container.mux(stream.encode())
    return path


def truncate(path: Path, keep: float = 0.5) -> Path:
    """Cut a file to its first `keep` fraction of bytes (a download that stopped)."""
    data = path.read_bytes()
    path.write_bytes(data[: int(len(data) * keep)])
    return path


def _write_pickle(path: Path, payload: object, python2: bool = False) -> None:
    path.write_bytes(py2_pickle(payload) if python2 else pickle.dumps(payload))


def write_images(folder: Path, images: np.ndarray, name: str) -> None:
    """Write frames as image files; `name` is a format string such as "im_{}.jpg" or "{}.png"."""
    folder.mkdir(parents=True, exist_ok=True)
    for t, image in enumerate(images):
        cv2.imwrite(str(folder / name.format(t)), cv2.cvtColor(image, cv2.COLOR_RGB2BGR))


def bridge_trajectory(root: Path, date: str | None, group: int, traj: int, n: int, *, cameras: int = 1,
                      instruction: str | None = "put the spoon in the pot", actions: int | None = None,
                      seed: int = 0, size: tuple[int, int] = (32, 32), python2: bool = False) -> Path:
    """A Bridge V2 raw trajectory as the robot stack records it: n images per camera (`images<k>/im_<t>.jpg`),
    `obs_dict.pkl` with state (n, 6), full_state (n, 7) and `time_stamp` as a Python list, `policy_out.pkl` a list of
    n - 1 (or `actions`) dicts whose last one is a zero action with identity transforms, `lang.txt` with the
    instruction and an annotator's confidence line (date given) or one line (a flat recording, `date=None`), and an
    `agent_data.pkl` that needs ROS classes to unpickle. `python2`: the two pickles as Python 2's cPickle wrote them
    (`py2_pickle`), else as Python 3's.

    With a date, the trajectory sits in BridgeData's release layout `<scene>/<task>/<date>/raw/traj_group<g>/traj<i>`;
    without one, directly in `root/traj<i>` (a user's own collection).
    """
    folder = (root / "toykitchen1" / "put_spoon" / date / "raw" / f"traj_group{group}" / f"traj{traj}" if date
              else root / f"traj{traj}")
    for camera in range(cameras):
        write_images(folder / f"images{camera}", frames(n, *size, seed=seed + camera), "im_{}.jpg")
    state = np.arange(n * 7, dtype=np.float64).reshape(n, 7) + 1000 * seed
    _write_pickle(folder / "obs_dict.pkl", {"state": state[:, :6], "full_state": state,
                                            "time_stamp": [1.6e9 + 0.2 * t for t in range(n)]}, python2)
    count = n - 1 if actions is None else actions
    steps = [{"actions": np.full(7, t + 100 * seed, np.float64), "new_robot_transform": np.eye(4),
              "delta_robot_transform": np.eye(4), "policy_type": "VRTeleopPolicy"} for t in range(count)]
    if steps:
        steps[-1]["actions"] = np.zeros(7)  # the recorder's closing step
    _write_pickle(folder / "policy_out.pkl", steps, python2)
    (folder / "agent_data.pkl").write_bytes(b"cgenpy.message\nMessage\n(tR.")  # a ROS message class
    if instruction is not None:
        (folder / "lang.txt").write_text(f"{instruction}\nconfidence: 1\n" if date else f"{instruction}\n")
    return folder


def bridge_numpy_file(path: Path, lengths: list[int], *, cameras: int = 1, size: tuple[int, int] = (32, 32)) -> Path:
    """An `out.npy` of BridgeData's numpy format (what AVDC trains on): a pickled object array of trajectories, each a
    dict with `observations` / `next_observations` (lists of dicts with `images<k>` uint8, `state` (7,),
    `time_stamp`), `actions` (a list of (7,) arrays, one per observation) and `terminals`. Trajectory i of T frames
    has frame colours `colour(t, seed=i)`, state[0] = 10 i + t and action[0] = 100 i + t."""
    trajectories = []
    for i, n in enumerate(lengths):
        images = {f"images{k}": frames(n + 1, *size, seed=i + 5 * k) for k in range(cameras)}

        def observation(t: int, images: dict = images, i: int = i) -> dict:
            return {**{key: value[t] for key, value in images.items()}, "state": np.full(7, 10.0 * i + t),
                    "time_stamp": 0.2 * t}

        trajectories.append({"observations": [observation(t) for t in range(n)],
                             "next_observations": [observation(t + 1) for t in range(n)],
                             "actions": [np.full(7, 100.0 * i + t) for t in range(n)], "terminals": [0] * n})
    path.parent.mkdir(parents=True, exist_ok=True)
    np.save(path, np.array(trajectories, dtype=object), allow_pickle=True)
    return path


def calvin_split(root: Path, n: int, annotations: list[tuple[int, int, str]], *, sequences: list[tuple[int, int]],
                 start: int = 1000) -> Path:
    """A CALVIN split folder: frames `start`..`start + n - 1` (static camera 32 x 32, gripper 16 x 32, depth
    32 x 32 and 16 x 16 in metres, robot_obs = the frame id), the given (start, end, text) annotations."""
    root.mkdir(parents=True, exist_ok=True)
    rgb = frames(n, 32, 32)
    gripper = frames(n, 16, 32, seed=3)
    for t in range(n):
        np.savez(root / f"episode_{start + t:07d}.npz", rgb_static=rgb[t], rgb_gripper=gripper[t],
                 depth_static=np.full((32, 32), 0.5 + 0.05 * t, np.float32),
                 depth_gripper=np.full((16, 16), 0.1 + 0.05 * t, np.float32),
                 actions=np.full(7, t, np.float64), rel_actions=np.full(7, t / 100, np.float64),
                 robot_obs=np.full(15, start + t, np.float64), scene_obs=np.zeros(24))
    np.save(root / "ep_start_end_ids.npy", np.array(sequences))
    (root / "lang_annotations").mkdir(exist_ok=True)
    np.save(root / "lang_annotations" / "auto_lang_ann.npy", {
        "language": {"ann": [a[2] for a in annotations], "task": [a[2].replace(" ", "_") for a in annotations],
                     "emb": np.zeros((len(annotations), 1, 384))},
        "info": {"episodes": [], "indx": [(a[0], a[1]) for a in annotations]}}, allow_pickle=True)
    return root


def avdc_metaworld_tree(root: Path, lengths: dict[str, dict[str, list[int]]], *, actions: bool = True,
                        separate_rollouts: bool = False, size: tuple[int, int] = (24, 32)) -> Path:
    """AVDC's released Meta-World layout: `<task>/<camera>/<episode:03d>/<frame:02d>.png`, `lengths[task][camera]`
    the frame counts of that camera's episode folders. Each episode folder holds the camera's `action.pkl` as
    released: a list with one entry per episode folder, entry e a list of N_e - 1 (4,) float64 arrays.

    Frame t of episode e has colour `colour(t, seed=e + 3 k)` and action [t + 100 e + 1000 k] * 4, where k = 0 for
    every camera (views of the same episodes) or, with `separate_rollouts`, the camera's position in `lengths[task]`.
    """
    for task, cameras in lengths.items():
        for k, (camera, counts) in enumerate(cameras.items()):
            k = k if separate_rollouts else 0
            per_episode = [[np.full(4, t + 100 * e + 1000 * k, np.float64) for t in range(n - 1)]
                           for e, n in enumerate(counts)]
            for e, n in enumerate(counts):
                folder = root / task / camera / f"{e:03d}"
                write_images(folder, frames(n, *size, seed=e + 3 * k), "{:02d}.png")
                if actions:
                    _write_pickle(folder / "action.pkl", per_episode)
    return root


def avdc_thor_tree(root: Path, lengths: dict[str, list[int]], size: int = 64) -> Path:
    """AVDC's released iTHOR layout: `<target>/<episode:03d>/frames/<frame:02d>.png` (64 x 64), no actions; frame t of
    episode e has colour `colour(t, seed=e)`."""
    for target, counts in lengths.items():
        for e, n in enumerate(counts):
            write_images(root / target / f"{e:03d}" / "frames", frames(n, size, size, seed=e), "{:02d}.png")
    return root


def generic_episode(path: Path, n: int, *, task: str = "open the drawer", actions: int | None = None,
                    seed: int = 0) -> Path:
    """One npz or HDF5 episode: rgb (n, 32, 32, 3), depth (n, 16, 16) metres, state (n, 3), actions (n or
    `actions`, 2); the task in `language` (an npz array, or an HDF5 root attribute)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    arrays = {"rgb": frames(n, 32, 32, seed=seed), "depth": np.full((n, 16, 16), 1.0, np.float32),
              "state": np.arange(n * 3, dtype=np.float32).reshape(n, 3),
              "actions": np.ones((n if actions is None else actions, 2), np.float32)}
    if path.suffix == ".npz":
        np.savez(path, language=np.array(task), **arrays)
    else:
        with h5py.File(path, "w") as h5:
            for key, value in arrays.items():
                h5.create_dataset(f"obs/{key}" if key != "actions" else key, data=value)
            h5.attrs["language"] = task
    return path
