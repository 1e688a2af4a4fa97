"""AVDC's action-from-video pipeline as plain NumPy / OpenCV (torch only for the RAFT and learned flow); no LeRobot.

Video (T, h, w, 3) uint8 + the first frame's depth (H, W) metres, object mask (H, W) bool and camera matrix (3, 4)
-> flow -> tracked object points -> one rigid motion per frame pair -> 3-D subgoals -> Meta-World actions.

Public API (stable; the AVDC policy builds on it):

    flow.py
        FlowEstimator                 protocol: estimator(frames (T, H, W, 3) uint8) -> flows (T-1, H, W, 2)
                                      float32, pixels (du, dv) from frame k to k+1; has a `name`.
        make_flow_estimator(name="dis", **options)   "dis" (preset="medium", upsample=1.0, patch_size, ...),
                                      "farneback", "raft" (weights=PATH required; nothing is downloaded),
                                      "learned" (RAFT-small, weights=PATH or the shipped LEARNED_FLOW_WEIGHTS).
        FLOW_BACKENDS, DEFAULT_FLOW_BACKEND, resize_flow(flow, (h, w)), rigid_flow(...) (true flow of rigid parts),
        rigid_flow_and_depth(...), visible_after_motion(flow, moved_depth, next_depth) (occlusion mask).
    flow_pairs.py
        generate_pairs(folder, tasks, seeds, image_size, cameras, perturb) -> one .npz of ScenePairs per task
        (frames, exact flows, visibility, object masks of perturbed expert scenes); load_scene_pairs(path).
    train_flow.py
        `videoglue-train-flow`: RAFT-small from scratch on those pairs (RAFT's recipe), resumable; HELD_OUT_TASKS.
    rigid.py
        fit_object_motion(points_world (N, 3) m, pixels_next (N, 2) px, camera_matrix (3, 4), *, options=None,
                          rng=0, weights=None (N,), **option_overrides) -> RigidFit(rotation (3, 3), translation (3,) m,
                          inliers (N,) bool, reprojection_px); a point X moves to rotation @ X + translation.
                          ValueError for fewer than 4 points, a degenerate set, or no consensus.
        FitOptions (solver "local" | "pnp", prior, RANSAC settings), SOLVER_PRESETS ("prior" = default,
        "reference", "pnp", "pnp-prior"), solver_options(name).
    object_plan.py
        plan_object_motion(frames (T, h, w, 3) uint8, depth (H, W), mask (H, W), camera_matrix (3, 4) of (H, W),
                           flow: FlowEstimator | precomputed flows (T-1, h, w, 2), *, num_points=500, fit=None,
                           rng=0, point_weights=None | "pixel", ...) -> ObjectPlan
        ObjectPlan: grasp_point (3,), motions (T-1, 4, 4), subgoals (T, 3) (property), grasp_pixel, points_world,
                    tracks (T, N, 2) (NaN once dropped), fits, lost_at, timing (PlanTiming: flow_s, tracking_s,
                    fit_s, total_s), flows, camera_matrix (of the video's size); with_grasp_point(p),
                    displacement_m, ObjectPlan.from_motions(grasp, motions).
        pixel_share_weights(uv (N, 2)) -> (N,) 1 / points in the same pixel (`point_weights="pixel"`).
        plan_consistency(plan) -> (tracked share at the last frame, -mean reprojection px): ranks plans made from
                    several imagined videos (higher is better).
    controller.py
        ControllerThresholds (the reference's values), decide_mode(subgoals) -> "grasp" | "push",
        AVDCController(thresholds, mode=None): set_plan(plan); step(hand (3,)) -> ControlStep(action (4,) in
        [-1, 1] or None, replan_due); replan(plan_or_None, hand) -> ControlStep; replans_left, stalled, mode.
    navigation.py
        navigation_actions(flows, depth, intrinsics (3, 3)) -> ["MoveAhead" | "RotateLeft" | "RotateRight" |
        "Done", ...]; scene_motions, motion_to_action, camera_motion, NavigationThresholds.
    points.py
        bilinear, sample_mask, warp, inside, medoid.

Resolution: the video may be smaller than the depth/mask image (a 64x64 or 128x128 generated video, the env's
image at its own size); `plan_object_motion` moves between the two with `camera.resize_camera_matrix` and
`camera.resize_pixels`. Per-task Meta-World facts (mask geoms, the grasp/push table) live in
`envs.metaworld_tasks`; the oracle rollouts (and their true flow) in `lerobot_videoglue.envs.metaworld_oracle`;
pictures in `viz`.
"""
