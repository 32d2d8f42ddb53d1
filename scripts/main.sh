#!/usr/bin/env bash
# Installs goalmine (release build of the Rust core) and runs the main job on
# built-in defaults: the kick-noise report for both profiles, with plots in out/.
source "$(dirname "${BASH_SOURCE[0]}")/_env.sh"

echo "==> pip install . (builds the Rust extension in release)"
python -m pip install --quiet .

mkdir -p out
for profile in v19 v11; do
    echo "==> goalmine physics kick-noise --profile $profile"
    goalmine physics kick-noise --profile "$profile" --trials 2000 --plot "out/kick_noise_$profile.png"
done
echo "==> plots: out/kick_noise_v19.png out/kick_noise_v11.png"
