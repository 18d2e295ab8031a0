# Action chunks from a LeRobotDataset root (SPEC §1): H actions per sample via delta_timestamps.
root: null          # null = the task's generated dataset under paths.data_dir (created if missing)
repo_id: null       # a LeRobot hub dataset (e.g. lerobot/pusht_keypoints): fetched once into LeRobot's cache
image_key: null     # the dataset's camera the policy reads as observation.image, resized to task.image_size
                    # (e.g. observation.images.image of LeRobot's LIBERO datasets); null: observation.image as is
horizon: 8          # H, the action chunk length (paper: 8); evaluation replans every H steps
batch_size: 64
val_fraction: 0.1   # episodes held out for val/loss and val/action_mse
num_workers: 0      # chunks of state-only datasets are in memory; >0 helps camera datasets
