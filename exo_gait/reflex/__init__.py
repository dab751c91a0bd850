"""SCONE GH2010 gait-state reflex controller: description and parameters (params.py), batched compiled controller (controller.py)."""
