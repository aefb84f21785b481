"""``skypilot_launch [FILE] [NAME:=VALUE ...]``: run a launch file as ``ros2 launch`` does.

ROS 2 from PyPI wheels has no ``ros2`` CLI (ros2launch is not among the wheels), so this runs a
launch file the way ``ros2 launch`` does: one ``launch.LaunchService`` with the arguments as its
argv, the file included through ``AnyLaunchDescriptionSource`` with the ``NAME:=VALUE`` pairs as
launch arguments. FILE defaults to this package's ``skypilot.launch.py``. ``--show-args`` lists
the file's arguments. The exit status is the launch service's (0, or 1 when the launch raised),
or 2 for a bad command line.
"""

from __future__ import annotations

import os
import sys

import launch
from ament_index_python.packages import get_package_share_directory
from launch.event_handlers import OnProcessExit
from launch.launch_description_sources import AnyLaunchDescriptionSource

from skypilot.errors import RefusedInputError, SkypilotError

USAGE = "usage: skypilot_launch [FILE] [--show-args] [NAME:=VALUE ...]"


def default_launch_file() -> str:
    return os.path.join(get_package_share_directory("skypilot_bringup"), "launch", "skypilot.launch.py")


def parse(argv: list[str]) -> tuple[str, list[tuple[str, str]], bool]:
    """(launch file, launch arguments, show_args) from the command line; ValueError with one line."""
    path, pairs, show = "", [], False
    for arg in argv:
        if arg == "--show-args":
            show = True
        elif ":=" in arg:
            name, _, value = arg.partition(":=")
            if not name:
                raise RefusedInputError(f"{arg!r}: a launch argument is NAME:=VALUE")
            pairs.append((name, value))
        elif not path and not arg.startswith("-"):
            path = arg
        else:
            raise RefusedInputError(f"unexpected argument {arg!r}")
    path = path or default_launch_file()
    if not os.path.isfile(path):
        raise RefusedInputError(f"{path}: no such launch file")
    return path, pairs, show


def show_arguments(path: str) -> None:
    source = AnyLaunchDescriptionSource(path)
    for arg in source.get_launch_description(launch.LaunchContext()).get_launch_arguments():
        default = "" if arg.default_value is None else " (default " + "".join(
            getattr(s, "text", "<substitution>") for s in arg.default_value) + ")"
        print(f"    {arg.name}:={default}\n        {arg.description}")


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    try:
        path, pairs, show = parse(args)
    except SkypilotError as exc:
        print(f"skypilot_launch: error: {exc}\n{USAGE}", file=sys.stderr)
        return 2
    if show:
        show_arguments(path)
        return 0
    failed: list[str] = []

    def on_exit(event, context) -> None:
        if event.returncode != 0 and not context.is_shutdown:
            failed.append(event.action.name)

    service = launch.LaunchService(argv=args)
    service.include_launch_description(launch.LaunchDescription([
        launch.actions.RegisterEventHandler(OnProcessExit(on_exit=on_exit)),
        launch.actions.IncludeLaunchDescription(AnyLaunchDescriptionSource(path), launch_arguments=pairs)]))
    code = service.run()
    if failed:
        print(f"skypilot_launch: error: {', '.join(failed)} exited with an error (see its line above)",
              file=sys.stderr)
    return code or (1 if failed else 0)


if __name__ == "__main__":
    raise SystemExit(main())
