# Anchored at the project folder so runs from any working directory land in the same place.
project_dir: ${dfx_project_dir:}
data_dir: ${.project_dir}/data          # generated LeRobotDatasets (git-ignored)
output_dir: ${.project_dir}/outputs     # runs/, sweeps/, tables/ (git-ignored)
