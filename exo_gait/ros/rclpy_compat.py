"""Every use of rclpy beyond its public API in this package, each with the reason it is needed.

The nodes import these names and never reach into rclpy's implementation themselves, so a new
rclpy release is checked here, in one file. Written against rclpy 7.1 (ROS 2 Jazzy).

- `RCLError`: the exception the middleware raises (a full reliable queue refusing a publish, a
  wait for acknowledgements on a shut-down context). rclpy exports no public name for it; its own
  modules take it from the implementation singleton as this one does.
- `take` and `SubscriptionWaitSet`: a subscription read without an executor. rclpy has no public
  call that takes one message from a subscription, nor a public wait set. Through an executor's
  spin_once per message the recorder managed 3,300 msg/s of a 60 s lock-step run and lost 39 of
  60,000 messages; taking them straight from the subscription it kept all 60,000 at 4,730 msg/s
  under load. The 1 kHz simulator ⇄ reflex_controller exchange reads its streams the same way.
  rclpy's own `wait_for_message` uses these same two calls.
- `refuse_unavailable_transitions`: rclpy's change_state service raises RCLError ("Transition is
  not registered") out of the executor for a transition id the current state lacks, so an
  operator's slip (`ros2 lifecycle set /assist_policy activate` while unconfigured) would kill the
  node, and the caller gets no answer. The public lifecycle API (trigger_* and the on_* callbacks)
  cannot intercept that service, so its callback is wrapped here.
"""
from __future__ import annotations

from typing import Callable

from lifecycle_msgs.srv import ChangeState, GetAvailableTransitions, GetState
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.node import Node

RCLError = _rclpy.RCLError
"""The middleware's error (rclpy's `_rclpy.RCLError`)."""


def take(sub):
    """The next message waiting on subscription `sub` (an rclpy message, or bytes when it is raw),
    or None when none is waiting. Never waits."""
    got = sub.handle.take_message(sub.msg_type, sub.raw)
    return None if got is None else got[0]


class SubscriptionWaitSet:
    """A reusable wait set for up to `capacity` subscriptions of `context` (no timers, clients,
    services or events)."""

    def __init__(self, context, capacity: int):
        self._ws = _rclpy.WaitSet(int(capacity), 0, 0, 0, 0, 0, context.handle)

    def wait(self, subscriptions, timeout_s: float) -> None:
        """Block until a message is waiting on any of `subscriptions` or `timeout_s` (s, wall) has
        passed; returns at once when one is already waiting. The caller then takes what came."""
        self._ws.clear_entities()
        for sub in subscriptions:
            self._ws.add_subscription(sub.handle)
        self._ws.wait(max(0, int(timeout_s * 1e9)))


def _own_service(node: Node, srv_type, name: str):
    """The lifecycle service `name` (change_state, get_state, ...) of type `srv_type` that rclpy's
    lifecycle interface made on `node` (found through Node.services)."""
    found = [srv for srv in node.services if srv.srv_type is srv_type and srv.srv_name.rsplit("/", 1)[-1] == name]
    if len(found) != 1:
        raise RuntimeError(f"{node.get_name()}: expected one {name} service ({srv_type.__name__}), found "
                           f"{len(found)}; is it a LifecycleNode with its communication interface enabled?")
    return found[0]


def refuse_unavailable_transitions(node: Node, on_refused: Callable[[int, str, dict[int, str]], None]) -> None:
    """Have lifecycle node `node`'s change_state service refuse (success=false) a transition id its
    current state has no transition for, instead of raising out of the executor; `on_refused(id,
    state label, {available id: label})` is called for each refusal (to warn, to count). A request
    by label is left to rclpy, which already answers success=false for a label it cannot resolve.

    The current state and its transitions are read through the node's own get_state and
    get_available_transitions services, whose answers are the lifecycle interface's public contract."""
    change_state = _own_service(node, ChangeState, "change_state")
    get_state = _own_service(node, GetState, "get_state").callback
    get_transitions = _own_service(node, GetAvailableTransitions, "get_available_transitions").callback
    rclpy_callback = change_state.callback

    def callback(request, response):
        wanted = request.transition
        if not wanted.label:
            listed = get_transitions(GetAvailableTransitions.Request(), GetAvailableTransitions.Response())
            available = {item.transition.id: item.transition.label for item in listed.available_transitions}
            if wanted.id not in available:
                state = get_state(GetState.Request(), GetState.Response()).current_state.label
                on_refused(wanted.id, state, available)
                response.success = False
                return response
        return rclpy_callback(request, response)

    change_state.callback = callback


__all__ = ["RCLError", "SubscriptionWaitSet", "refuse_unavailable_transitions", "take"]
