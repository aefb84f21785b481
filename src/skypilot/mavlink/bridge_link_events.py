"""The link's ups and downs, as the vehicle bridge meets them: a mixin of ``VehicleBridge``.

A link lost in OFFBOARD stops the plan and the setpoint stream (PX4's offboard-loss failsafe
holds); in mission mode PX4 flies on the checked mission. On (re)connect the bridge asks for
home, reads PX4's failsafe and vision parameters once, sets up the vision stream and restores
the state it had (a hold stays a hold, the mission is read back and compared). PX4 leaving
OFFBOARD on its own while the bridge flies pauses the plan (``_left_offboard``).
"""

from __future__ import annotations

import logging
import threading

from .bridge_state import HOLDS, BridgeState, settle
from .mission import missions_equal
from .params import SAFETY_PARAMS, VISION_PARAMS, check_safety_params, check_vision_params, read_param

log = logging.getLogger("skypilot.mavlink.bridge")
S = BridgeState


class BridgeLinkEvents:
    """Link loss, link restored, PX4 leaving OFFBOARD, for ``VehicleBridge``."""

    def _left_offboard(self, mode: str) -> None:
        """PX4 left OFFBOARD on its own (offboard-loss failsafe, a pilot, a GCS) while we were
        flying a plan: say so (the node turns /diagnostics WARN), stop streaming, and hold
        the plan until ``start()``; "flying ... in OFFBOARD" would be a lie from here on."""
        flying = (self._fly_thread is not None and self._fly_thread.is_alive()
                  and not self._fly_stop.is_set())
        # every mode change of ours (hold, land, RTL, breach, plan complete) first stops the
        # plan and the stream; one that finds either still running came from elsewhere
        if self.config.link_mode != "offboard" or not (flying or self.offboard.streaming):
            return
        # PX4 reports its mode at 1 Hz: the bridge's own last mode (its plan-complete hold), first
        # seen while it streams to take OFFBOARD again (a refused plan's walk to the cell centre),
        # is no PX4 leaving OFFBOARD (the sim with PX4's 1 Hz HEARTBEAT: FAILSAFE, the replan refused)
        if mode == self.commands.mode_accepted:
            return
        self._preempt(f"PX4 leaving OFFBOARD for {mode}")
        self._pool.submit(self.offboard.stop)
        if not self._go(S.FAILSAFE, f"PX4 left OFFBOARD for {mode}"):
            return  # a breach's own hold: the breach stands
        self._status = (f"PX4 left OFFBOARD for {mode} while the bridge was flying (failsafe, "
                        "pilot or GCS): plan paused; call start to resume")
        log.warning(self._status)
        self._pool.submit(self._emit_progress)


    def _on_connection(self, up: bool) -> None:
        if not up:
            self._mode_current = False
            if self.config.link_mode == "offboard":
                # our setpoints cannot arrive: stop, and let PX4's offboard-loss failsafe hold;
                # back on the link nothing flies until start()
                with self._lock:
                    flying = self._fly_thread is not None and self._fly_thread.is_alive()
                held = self.machine.holding or flying or self.offboard.streaming
                was = self.machine.effective
                resume = was if was in (S.BREACH, S.FAILSAFE, S.STALLED, S.LANDING, S.RETURNING) \
                    else settle(held, False)
                self._preempt("the loss of the link")
                self._pool.submit(self.offboard.stop)
                self._status = "link lost: plan paused; PX4 holds on its offboard-loss failsafe"
            else:
                # the uploaded mission passed the geofence check; PX4 flies on, or acts per
                # NAV_DLL_ACT: back on the link the bridge carries on as it was
                resume = self.machine.effective
                self._status = "link lost: PX4 continues the checked mission (or acts per NAV_DLL_ACT)"
            self.machine.to(S.LINK_LOST, "no message from the autopilot", resume=resume)
            log.warning(self._status)
            self._emit_progress()
        else:
            self._pool.submit(self._after_connect)

    def _after_connect(self) -> None:
        if not self.height_checked.is_set() and not self._height_asked:
            # its own thread: an autopilot without these parameters costs a timeout, and
            # nothing but a take-off needs the answer (it waits for it)
            self._height_asked = True
            threading.Thread(target=self._check_height_source, name="bridge-height",
                             daemon=True).start()
        self.commands.request_message(242)  # HOME_POSITION (PX4 also streams it)
        if self.config.param_check != "off" and not self._param_warnings:
            vision = self.config.vision.mode
            names = SAFETY_PARAMS + (VISION_PARAMS if vision != "off" else ())
            values = {name: read_param(self.link, name) for name in names}
            self._param_warnings = tuple(check_safety_params(values, self.link.config.gcs_heartbeat)
                                         + check_vision_params(values, vision, self.config.vision.yaw,
                                                              self.config.vision.velocity))
            for w in self._param_warnings:
                log.warning("PX4 parameter check: %s", w)
            self.params_checked = True
        self._vision_setup()
        if self.machine.state is S.STARTING:
            self._go(S.IDLE, "link up")
            self._status = "connected"
            return
        if self.machine.state is S.LINK_LOST:
            resume = self.machine.resume or S.IDLE
            self.machine.to(resume, "link restored", link_up=True)
            if resume in HOLDS and self._armed:
                res = self.commands.set_mode("hold")
                if res.ok:
                    self._status = "link restored: holding; call start to resume"
                else:
                    self._fail(f"link restored; hold failed: {res.describe()}")
            else:
                self._status = "link restored"
            if self._uploaded:  # the mission may have changed while we were away
                result, items = self.missions.download()
                if result.ok and not missions_equal(items, self._uploaded):
                    self._status += "; mission on vehicle differs from ours"
                    log.warning("mission on vehicle differs from the one uploaded")
            log.warning(self._status)
            self._emit_progress()
        else:  # a second connect without a loss between them: nothing to restore
            self._status = "connected"

