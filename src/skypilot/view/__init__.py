"""The operator's live view, pure Python (no rclpy): what the ``skypilot_view`` node shows.

* :mod:`skypilot.view.picture`: the coverage grid as cell classes and colours;
* :mod:`skypilot.view.state`: the latest of every input, and its JSON snapshot for the page;
* :mod:`skypilot.view.foxglove_json`: the same as Foxglove schema messages (JSON encoding);
* :mod:`skypilot.view.guard`: who may command (bind policy, token) and how often (rate limit);
* :mod:`skypilot.view.console`: the console page's HTTP server (static files and a JSON API).

docs/live_view.md tells the operator how to open the console and Foxglove.
"""
