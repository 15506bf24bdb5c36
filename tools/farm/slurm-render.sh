#!/usr/bin/env bash
# A Slurm job array: each task renders one part of the playback steps into one shared folder.
# sbatch --array=0-7 tools/farm/slurm-render.sh ANIMATION_FILE OUT_DIR [keyframer-render options...]
#SBATCH --job-name=keyframer-render
#SBATCH --cpus-per-task=2
#SBATCH --output=keyframer-render-%A_%a.log
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# Under sbatch the script is copied to a spool folder: point KEYFRAMER_HOME at the checkout.
home=${KEYFRAMER_HOME:-$here/../..}
export KEYFRAMER_RENDER=${KEYFRAMER_RENDER:-$home/build/release/keyframer-render}
exec "$home/tools/farm/render-part.sh" "${SLURM_ARRAY_TASK_ID:?run under sbatch --array}" \
  "${SLURM_ARRAY_TASK_COUNT:?run under sbatch --array}" "$@"
