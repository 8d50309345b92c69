"""Cortical area behaviours: the coordinated control program of figure 40 (section VI.8).

Each class is registered under the ``behaviour.kind`` its area file names. Signals are rates
in [0, 1]; "[x]" below is 1 when the condition x holds, else 0, and every target is reached
through the area's first-order dynamics (:class:`~cortexmodel.modules.registry.AreaModule`),
so every switch is a continuous signal. The ``world`` gives what the senses report about the
body and the object (the "current state information" of section VI.8); its fields are listed
in :class:`cortexmodel.sim.world.World`.
"""

from __future__ import annotations

from typing import ClassVar

from cortexmodel.modules.registry import AreaModule, Inputs, clip01, register


@register("visual_features")
class VisualFeatures(AreaModule):
    """Visual areas 17/18/19: object location, size and orientation from the retinal image
    (the perceptual schemas Visual Location, Size, Orientation; section V.1)."""

    def targets(self, inputs: Inputs, world) -> dict[str, float]:
        return {"visual_object_features": clip01(inputs.signal("retinal_image"))}


@register("parietal_grasp")
class ParietalGrasp(AreaModule):
    """Area 7: extracts the object's features and issues the grasp command (VI.8).

    The grasp command comes ``grasp_command_latency_s`` after the features are clear
    (input > 0.5) and is withdrawn when the task is done (the object lifted).
    """

    def __init__(self, spec, dt_s):
        super().__init__(spec, dt_s)
        self.seen_s = 0.0

    def targets(self, inputs, world):
        features = clip01(inputs.signal("visual_object_features"))
        self.seen_s = self.seen_s + self.dt_s if features > 0.5 else 0.0
        command = float(self.seen_s >= self.params["grasp_command_latency_s"]
                        and not world.task_done)
        return {"grasp_command": command, "task_features": features,
                "opposition_vector": features, "object_location": features,
                "approach_vector_request": command}

    def internals(self):
        return {"features_seen_s": self.seen_s}


@register("approach_vector")
class ApproachVector(AreaModule):
    """FEF: runs the Approach Vector Selector and suppresses reaching until the body is
    oriented (sections VI.6, VI.8).

    The selector's network settles in ``converged_tau`` time constants of
    ``selector_time_constant_s`` (its result, computed by :mod:`cortexmodel.selector`, is given
    by the world); its progress advances at the rate of area 7's request, so a weakened
    request slows it. Reach suppression is ``1 - body orientation`` (PM's Orient Trunk).
    """

    def __init__(self, spec, dt_s):
        super().__init__(spec, dt_s)
        self.progress = 0.0

    def targets(self, inputs, world):
        request = clip01(inputs.signal("approach_vector_request"))
        settle_s = world.selector_converged_tau * self.params["selector_time_constant_s"]
        if request > 0.5 and self.progress < 1.0:
            self.progress = min(1.0, self.progress + request * self.dt_s / settle_s)
        converged = float(self.progress >= 1.0)
        body_oriented = clip01(inputs.signal("trunk_orientation"))
        return {"desired_wrist_location": converged * request,
                "reach_suppression": 1.0 - body_oriented}

    def internals(self):
        return {"selector_progress": self.progress}


@register("premotor")
class Premotor(AreaModule):
    """PM: Orient Trunk and Move Arm (sections VI.4, VI.8).

    Orient Trunk turns the body towards the object on the grasp command (own time constant
    ``orient_trunk_time_constant_s``). Move Arm's command is the desired wrist location,
    released when FEF's suppression drops below one half. PM also reports the wrist as located
    (error within ``location_tolerance_mm`` of the current transport goal) in peripersonal space.
    """

    signal_time_constants: ClassVar[dict[str, str]] = {
        "trunk_orientation": "orient_trunk_time_constant_s"}

    def targets(self, inputs, world):
        grasp = clip01(inputs.signal("grasp_command"))
        desired = clip01(inputs.signal("desired_wrist_location"))
        released = clip01((0.5 - inputs.signal("reach_suppression")) / 0.25)
        arm = desired * released
        located = float(world.wrist_error_mm <= self.params["location_tolerance_mm"])
        return {"trunk_orientation": grasp, "arm_command": arm,
                "wrist_location_peripersonal": arm * located}


@register("vf_gating")
class VirtualFingerGating(AreaModule):
    """Area 5: virtual-finger requirements, and the kinesthetic/cutaneous gate (VI.3, VI.8).

    The requirements follow area 7's grasp command and task features. The gate ``g`` switches
    from kinesthetic (0) to cutaneous (1) when tactile input reports both pads in contact (mean
    tactile input > 0.75; one pad gives 0.5), with
    ``gate_switch_time_constant_s``. Once switched, cutaneous gating is held by contact itself
    (tactile following), so the gates are ``kinesthetic = req (1 - g)`` and
    ``tactile = max(req, contact) g``.
    """

    signal_time_constants: ClassVar[dict[str, str]] = {
        "kinesthetic_gate": "gate_switch_time_constant_s",
        "tactile_gate": "gate_switch_time_constant_s"}

    def targets(self, inputs, world):
        req = clip01(inputs.signal("grasp_command")) * clip01(inputs.signal("task_features"))
        contact = clip01(inputs.mean_signal("vf_state_tactile"))
        g = float(contact > 0.75)
        return {"vf_requirements": req, "kinesthetic_gate": req * (1.0 - g),
                "tactile_gate": max(req, contact) * g, "dorsal_column_gating": req}


@register("opposition_space")
class OppositionSpace(AreaModule):
    """APA: the desired preshape from the desired wrist location and the VF requirements
    (sections VI.4, VI.8); it commands Orient Wrist and blocks Enclose while the grasping plane
    is more than ``orientation_tolerance_rad`` from the object plane.

    The VF requirements come from area 5 or, through the visually selected approach (FEF's
    desired wrist location, computed from area 7's object features), from vision at
    ``visual_preshape_gain``: ``preshape = desired location * max(req, visual_preshape_gain)``.
    Without area 5 the preshape therefore relies on vision alone (Jeannerod et al. 1984,
    section VI.3); the trial adds its open-loop variability (``visual_preshape_noise_mm``).
    """

    def targets(self, inputs, world):
        req = max(clip01(inputs.signal("vf_requirements")), self.params["visual_preshape_gain"])
        preshape = clip01(inputs.signal("desired_wrist_location")) * req
        misaligned = float(world.orientation_error_rad > self.params["orientation_tolerance_rad"])
        return {"desired_preshape": preshape, "orientation_command": preshape,
                "enclose_orientation_block": preshape * misaligned}


@register("enclose_inhibitor")
class EncloseInhibitor(AreaModule):
    """SMA: inhibits Enclose, through the tactile MI-SI channel, until the wrist is located and
    oriented (sections VI.5, VI.8).

    ``inhibition = 1 - [grasp in progress] [located] [oriented] [preshaped]``: the grasp is in
    progress while area 7's grasp command is on; located needs PM's report (> 0.5) and the
    wrist within ``location_tolerance_mm`` of its goal, or a pad touching the object,
    oriented needs APA's Enclose orientation block below one half (APA reports the grasping
    plane within its tolerance of the object plane), and preshaped needs kinesthetic VF state
    from SI (> 0.5) showing the fingers at VF_p ("when the hand is postured correctly at
    (VF1_p, VF2_p) and the wrist transported to a general ballpark location", section V.5).
    When the grasp command ends, inhibition returns and the tactile loop lets go (release).
    """

    def targets(self, inputs, world):
        grasp = clip01(inputs.signal("grasp_command")) > 0.5  # area 7's grasp command
        # a pad touching the object also reports the hand at it (the tactile input SMA gets
        # from areas 1 and 2): a touch before the ballpark ends the transport, Enclose follows
        touch = inputs.mean_signal("vf_state_tactile") > 0.25
        located = touch or (inputs.signal("wrist_location_peripersonal") > 0.5
                            and world.wrist_error_mm <= self.params["location_tolerance_mm"])
        # oriented as APA reports it: its Orient Wrist block has lifted (a silent APA reports
        # no misalignment, so Enclose is no longer held back for the orientation)
        oriented = inputs.signal("enclose_orientation_block") < 0.5
        preshaped = inputs.signal("vf_state_kinesthetic") > 0.5 and world.preshaped
        return {"enclose_inhibition": 1.0 - float(grasp and located and oriented and preshaped)}


@register("motor_cortex")
class MotorCortex(AreaModule):
    """MI (with SI): virtual-to-real finger mapping and the two transcortical loops (VI.2, VI.8).

    - desired preshape = the largest of APA's desired preshape and area 5's VF requirements
      times PM's arm command (the direct area 5 -> MI projection, section VI.2: the VF mapping
      reaches MI without APA's opposition space, so without APA the hand still preshapes but
      is not oriented);
    - kinesthetic loop = ``kinesthetic_loop_gain * kinesthetic gate * kinesthetic feedback``;
      the Preshape is driven by ``max(kinesthetic loop, visual_feedforward_gain)``: without
      area 5's kinesthetic gating, an open-loop, visually guided command remains;
    - tactile channel = ``(1 - SMA inhibition) (1 - APA's block)``;
    - Preshape drive = desired preshape * loop; Enclose drive = Preshape drive * channel;
    - hold (tactile following) = ``tactile_loop_gain * tactile gate * tactile feedback *
      tactile channel``.

    The command to the real fingers is the largest drive; which program it carries is recorded
    as the module's internals and read by the finger schemas (scaled by the MI -> spinal gain).
    """

    def __init__(self, spec, dt_s):
        super().__init__(spec, dt_s)
        self.drives = {"preshape": 0.0, "enclose": 0.0, "hold": 0.0}

    def targets(self, inputs, world):
        p = self.params
        preshape = clip01(max(inputs.signal("desired_preshape"),
                              inputs.signal("vf_requirements") * inputs.signal("arm_command")))
        kin_loop = clip01(p["kinesthetic_loop_gain"] * inputs.signal("kinesthetic_gate")
                          * clip01(inputs.signal("vf_state_kinesthetic")))
        loop = max(kin_loop, p["visual_feedforward_gain"])
        channel = (clip01(1.0 - inputs.signal("enclose_inhibition"))
                   * clip01(1.0 - inputs.signal("enclose_orientation_block")))
        hold = clip01(p["tactile_loop_gain"] * inputs.signal("tactile_gate")
                      * clip01(inputs.signal("vf_state_tactile")) * channel)
        self.drives = {"preshape": preshape * loop, "enclose": preshape * loop * channel,
                       "hold": hold, "tactile_channel": channel}
        command = max(self.drives["preshape"], self.drives["enclose"], hold)
        gates = clip01(inputs.signal("kinesthetic_gate") + inputs.signal("tactile_gate"))
        return {"motor_command_real_fingers": command,
                "direction_signal": clip01(inputs.signal("arm_command")),
                "dorsal_column_filter": gates, "efference_copy": command}

    def internals(self):
        return dict(self.drives)


@register("kinesthetic_si")
class KinestheticSI(AreaModule):
    """Area 3a: kinesthetic VF state from the thalamic relay of muscle and joint afferents."""

    def targets(self, inputs, world):
        relay = clip01(inputs.signal("thalamocortical_relay"))
        return {"vf_state_kinesthetic": relay * world.kinesthetic_level}


@register("tactile_si")
class TactileSI(AreaModule):
    """Areas 3b and 1: tactile VF state (the fraction of pads in contact), from the thalamic
    relay or the mean of the other SI areas' tactile state, whichever is larger (a mean, so
    that the reciprocal SI connections do not amplify one pad's contact into two)."""

    def targets(self, inputs, world):
        relay = clip01(inputs.signal("thalamocortical_relay"))
        tactile = clip01(max(relay * world.contact_level, inputs.mean_signal("vf_state_tactile")))
        return {"vf_state_tactile": tactile}


@register("multimodal_si")
class MultimodalSI(AreaModule):
    """Area 2: combines kinesthetic and tactile VF state (real-to-virtual finger mapping)."""

    def targets(self, inputs, world):
        relay = clip01(inputs.signal("thalamocortical_relay"))
        kin = clip01(max(inputs.mean_signal("vf_state_kinesthetic"),
                         relay * world.kinesthetic_level))
        tac = clip01(max(inputs.mean_signal("vf_state_tactile"), relay * world.contact_level))
        return {"vf_state_kinesthetic": kin, "vf_state_tactile": tac,
                "vf_state_multimodal": max(kin, tac)}
