<!-- Driver types of the human traffic in demand mode (TrafficConfig.demand = "flow";
     docs/scenario.md, "Demand mode"). One SUMO vTypeDistribution, HV_mix: three drivers
     built on the HV vType of vtypes.add.xml (IDM, LC2013, the same 5 m x 2 m body and
     limits), differing in headway, desired speed (speedFactor: the lane limit times it)
     and lane-change assertiveness. symco_sumo.sim.traffic reads the probabilities and
     draws each vehicle's type with the episode's seed (so that its departure speed fits
     that type); a route file of your own may use type="HV_mix" and let SUMO draw. -->
<additional>
    <vTypeDistribution id="HV_mix">
        <vType id="HV_calm" probability="0.3" vClass="passenger" length="5" width="2"
               minGap="2.5" maxSpeed="30" accel="2" decel="4.5" emergencyDecel="9"
               carFollowModel="IDM" tau="1.2" delta="4" speedFactor="0.9" speedDev="0"
               laneChangeModel="LC2013" lcCooperative="0.5" lcAssertive="0.7"
               color="120,170,255"/>
        <vType id="HV_normal" probability="0.5" vClass="passenger" length="5" width="2"
               minGap="2" maxSpeed="30" accel="2.6" decel="4.5" emergencyDecel="9"
               carFollowModel="IDM" tau="0.8" delta="4" speedFactor="1" speedDev="0"
               laneChangeModel="LC2013" lcCooperative="0.2" lcAssertive="1"
               color="0,120,255"/>
        <vType id="HV_assertive" probability="0.2" vClass="passenger" length="5" width="2"
               minGap="1.5" maxSpeed="33" accel="3" decel="5" emergencyDecel="9"
               carFollowModel="IDM" tau="0.5" delta="4" speedFactor="1.1" speedDev="0"
               laneChangeModel="LC2013" lcCooperative="0" lcAssertive="1.5"
               color="0,60,200"/>
    </vTypeDistribution>
</additional>
