<!-- Role vTypes of symco-sumo. The vType id is the role, so SUMO's FCD output
     (attribute "type") says which trajectory is an HV, an AV or the mission vehicle.

     HV / mission_HV: SUMO's IDM car-following (Treiber's Intelligent Driver Model, as
     highway-env's IDMVehicle). Parameters of highway-env's IDM (docs/paper.md, "highway-env's merge"):
     comfortable acceleration 3 m/s^2, comfortable deceleration 5 m/s^2, exponent
     delta 4, 5 m x 2 m bodies, desired speed 30 m/s (maxSpeed). Headway tau 0.4 s and
     minGap 2 m are a scenario choice (SUMO accepts any tau > 0; the step length of 0.1 s
     keeps IDM stable well below it): they make the platoon dense at 25 m/s, 21.5 m centre
     to centre (docs/scenario.md), so that a merge needs somebody to open a gap. No speed
     deviation: randomness comes from the spawn, not from SUMO's per-vehicle speed factors.
     Lane changes: SUMO's LC2013 where the paper has MOBIL; LC2013 has no politeness
     factor, its lcCooperative plays that role. lcCooperative 0 for the cruising HVs:
     humans on the main road do not slow down to let the mission vehicle in (the paper's
     premise: only the AVs can create the gap). The mission HV is a cautious merger:
     lcAssertive 0.15 (LC2013 divides the gap it needs by this, default 1), so it takes a
     gap only when the vehicle behind is slower or far enough back; with the default it
     squeezes into any gap one braking AV opens (docs/scenario.md, the probes).

     AV / mission_AV: the same body and acceleration limits; their speed and lanes are
     commanded by symco_sumo.sim.control each policy step with SUMO's safety checks
     switched off (speed mode 6, lane-change mode 0), so a bad policy can crash. -->
<additional>
    <vType id="HV" vClass="passenger" length="5" width="2" minGap="2" maxSpeed="30"
           accel="3" decel="5" emergencyDecel="9" carFollowModel="IDM" tau="0.4" delta="4"
           speedFactor="1" speedDev="0" laneChangeModel="LC2013" lcCooperative="0"
           lcSpeedGain="1" lcKeepRight="1" color="0,120,255"/>
    <vType id="mission_HV" vClass="passenger" length="5" width="2" minGap="2" maxSpeed="30"
           accel="3" decel="5" emergencyDecel="9" carFollowModel="IDM" tau="0.4" delta="4"
           speedFactor="1" speedDev="0" laneChangeModel="LC2013" lcAssertive="0.15"
           color="255,200,0"/>
    <vType id="AV" vClass="passenger" length="5" width="2" minGap="2" maxSpeed="35"
           accel="3" decel="5" emergencyDecel="9" carFollowModel="IDM" tau="0.4" delta="4"
           speedFactor="1" speedDev="0" laneChangeModel="LC2013" color="50,200,50"/>
    <vType id="mission_AV" vClass="passenger" length="5" width="2" minGap="2" maxSpeed="35"
           accel="3" decel="5" emergencyDecel="9" carFollowModel="IDM" tau="0.4" delta="4"
           speedFactor="1" speedDev="0" laneChangeModel="LC2013" color="255,120,0"/>
</additional>
