#!/usr/bin/python3
"""rostest (rviz_screenshot.test): rviz under Xvfb shows the robot; the PNG is kept."""
import os
import subprocess
import sys
import unittest

import numpy as np
import rospkg
import rospy
import rostest
from PIL import Image


def robot_pixels(rgb):
    """Pixels of the robot's materials ("dark" 0.25/0.27/0.30, "grey" 0.35/0.38/0.42 under any
    shading): bluish greys, b > r by ~20%. Background (48,48,48) and the grid are neutral grey,
    the terrain is brown (r > b), the CoM marker and force arrows red."""
    r, g, b = (rgb[..., i].astype(float) for i in range(3))
    return (b >= 25) & (b <= 230) & (b >= 1.08 * r) & (b - r >= 5) & (g >= r) & (b >= g)


class RvizScreenshot(unittest.TestCase):
    def test_screenshot_shows_the_robot(self):
        artifacts = rospy.get_param("~artifacts", "/tmp")
        config = rospy.get_param("~rviz_config")
        settle = float(rospy.get_param("~settle", 15.0))
        os.makedirs(artifacts, exist_ok=True)
        png = os.path.join(artifacts, "rviz_screenshot.png")
        if os.path.exists(png):
            os.remove(png)
        # the graph is up: states flow
        rospy.wait_for_message("/cassie/state", rospy.AnyMsg, timeout=60.0)
        shot = os.path.join(rospkg.RosPack().get_path("cassie_irl"), "test", "rostest", "rviz_shot.sh")
        proc = subprocess.run(
            ["xvfb-run", "-a", "-s", "-screen 0 1280x800x24", shot, config, png, str(settle)],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=settle + 90.0)
        self.assertEqual(proc.returncode, 0, proc.stdout.decode(errors="replace")[-2000:])
        self.assertTrue(os.path.exists(png), "no screenshot written")
        rgb = np.asarray(Image.open(png).convert("RGB"))
        self.assertEqual(rgb.shape[:2], (800, 1280))
        # not blank: the image varies, and is not all background
        self.assertGreater(rgb.std(), 8.0, "the screenshot is blank")
        # the 3D view (right of the displays panel, between the tool and status bars): the panel's
        # blue text must not count as robot
        view = rgb[70:760, 370:1260]
        robot = robot_pixels(view)
        fraction = robot.mean()
        rows, cols = np.nonzero(robot)
        print("rviz screenshot %s: %.2f %% robot pixels, std %.1f" % (png, 100 * fraction, rgb.std()))
        self.assertGreater(fraction, 0.003, "the robot is not in the picture (%.4f)" % fraction)
        # the robot stands in the middle of the view, taller than wide
        self.assertLess(abs(cols.mean() - view.shape[1] / 2), view.shape[1] / 4)
        self.assertGreater(rows.max() - rows.min(), 100)


if __name__ == "__main__":
    rospy.init_node("test_rviz_screenshot")
    rostest.rosrun("cassie_irl", "rviz_screenshot", RvizScreenshot, sys.argv)
