"""The final heap of a run as `sandpile angle` measures it, for the bench scripts that run the base
scene (time_to_angle, skin_study, seed_spread)."""
import json
import subprocess


def heap_angle(sandpile, inputs, scene=None):
    """Spheres in the heap, its angle and the angle's error (degrees) in the last frame of
    `inputs` (a run.h5, or dump files with the scene that gives their plate). The angle and its
    error are None where no angle could be fitted (a CSV writer leaves them empty)."""
    extra = ["--scene", str(scene)] if scene else []
    out = subprocess.run([str(sandpile), "angle", *map(str, inputs), *extra], check=True, capture_output=True,
                         text=True).stdout
    j = json.loads(out)
    return j["heap_particles"], j["result"].get("angle_degrees"), j["result"].get("angle_error_degrees")
