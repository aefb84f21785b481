"""rosbag2 bags without ROS: read and write them with ``rosbags`` (sqlite3 or MCAP).

``ros2 bag`` is not installable on every machine that runs our tests, and flight logs are
regression data: the core reads and writes bags itself. Message types are the ROS 2 Jazzy
standard set plus skypilot_msgs, registered from the ``.msg`` files in this repository (or a
``share/skypilot_msgs/msg`` folder of an install), so no ROS installation is needed.

One concept per module: ``messages`` (a message, the error, the typestore), ``layout`` (the
folder and its metadata.yaml), ``mcap_scan`` (an MCAP read record by record: what survives of
a cut file), ``storage`` (one storage file, whole or damaged), ``reader`` (a bag folder),
``writer`` (bags that survive a kill), ``recover``, ``slicing``, ``health`` (what a bag's log
times and sources say before it is replayed).
"""

from skypilot.bags.layout import CONFIG_KEY, PUBLISHERS_KEY, RECORDING_KEY, read_bag_config, read_layout
from skypilot.bags.messages import BagError, BagMessage, skypilot_typestore
from skypilot.bags.reader import bag_damage, bag_topics, read_bag
from skypilot.bags.recover import Recovery, recover_bag
from skypilot.bags.slicing import slice_bag
from skypilot.bags.writer import BagWriter

__all__ = ["CONFIG_KEY", "PUBLISHERS_KEY", "RECORDING_KEY", "BagError", "BagMessage", "BagWriter", "Recovery",
           "bag_damage", "bag_topics", "read_bag", "read_bag_config", "read_layout", "recover_bag",
           "skypilot_typestore", "slice_bag"]
