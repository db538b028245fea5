<!-- The whole mission in the simulator: simulator (sim.launch), both detectors, estimator, frame
     broadcaster and mission (ground.launch) in one nodelet manager, so images pass between them by
     pointer. split_landing.launch splits the same nodes over two machines as the paper ran them.
       roslaunch deck_landing sim_landing.launch                       # the paper's moving-deck run, rviz if a display exists
       roslaunch deck_landing sim_landing.launch scenario:=$(rospack find deck_landing)/config/scenarios/landing_stationary.yaml seed:=3 rviz:=false
     Arguments:
       scenario  scenario YAML (config/scenarios/)       seed   >= 0 overrides the scenario's seed
       rviz      start rviz (default: when DISPLAY is set) rate  real-time factor; 0 runs in lockstep as fast as it can
       auto_start  start the mission at once (else: rosservice call /mission/start)
       land      false: hover over the H and never land (the paper's hover experiments)
       duration  simulated seconds the simulator runs (0: until stopped)
       camera_switching  one camera streams at a time, as on the AR.Drone (the mission selects it);
                 false: both cameras stream all the time
       container true: the manager is a deck_landing nodelet_container that loads every nodelet
                 itself (one process instead of a manager and six `nodelet load` processes)
       hold_until_subscribed  lockstep: more simulator topics the clock waits for (a recorder's)
       interface native: the mission speaks the simulator's topics; ardrone: it flies through
                 deck_landing/ArdroneBridge and a simulated ardrone_autonomy driver, the
                 simulator's own topics under sim/ (docs/ardrone.md)
       video_latency  ardrone: the images' delay the bridge takes off their stamps [s] (the
                 scenarios' envelope, config/envelopes/paper_lab.yaml: 0.1)
       velocity_hold  false: the mission's own commands fly level, as the paper's, and the search
                 turns in place (ground.launch) -->
<launch>
  <arg name="scenario" default="$(find deck_landing)/config/scenarios/demo.yaml"/>
  <arg name="seed" default="-1"/>
  <arg name="rviz" default="$(eval optenv('DISPLAY', '') != '')"/>
  <arg name="rate" default="1.0"/>
  <arg name="auto_start" default="true"/>
  <arg name="land" default="true"/>  <!-- false: hover over the H until stopped (Tables 1-2) -->
  <arg name="duration" default="0.0"/>
  <arg name="camera_switching" default="true"/>
  <arg name="hold_until_subscribed" default="[]"/>
  <arg name="lockstep_timeout" default="1.0"/>
  <arg name="manager" default="deck_landing_manager"/>
  <arg name="workers" default="1"/>  <!-- the nodelet manager's worker threads -->
  <arg name="container" default="false"/>
  <arg name="interface" default="native"/>
  <arg name="video_latency" default="0.1"/>
  <arg name="ardrone_hold_subscribers" default="1"/>
  <arg name="ardrone_hold_until_advertised" default="[]"/>
  <arg name="ardrone_lost_toggles" default="0"/>
  <arg name="velocity_hold" default="true"/>
  <arg name="mode" value="$(eval 'lockstep' if float(rate) == 0.0 else 'paced')"/>

  <include file="$(find deck_landing)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rviz" value="false"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="rate" value="$(eval arg('rate') if float(arg('rate')) > 0.0 else 1.0)"/>
    <arg name="duration" value="$(arg duration)"/>
    <arg name="lockstep_timeout" value="$(arg lockstep_timeout)"/>
    <arg name="hold_until_connected" value="true"/>
    <arg name="manager" value="$(arg manager)"/>
    <!-- The mission starts on the front camera: streaming it alone from the first tick keeps the
         run independent of when the mission's (latched) selection arrives. -->
    <arg name="camera_channel" value="$(eval 'front' if camera_switching else 'both')"/>
    <arg name="container" value="$(arg container)"/>
    <arg name="hold_until_subscribed" value="$(arg hold_until_subscribed)"/>
    <arg name="interface" value="$(arg interface)"/>
    <arg name="ardrone_hold_subscribers" value="$(arg ardrone_hold_subscribers)"/>
    <arg name="ardrone_hold_until_advertised" value="$(arg ardrone_hold_until_advertised)"/>
    <arg name="ardrone_lost_toggles" value="$(arg ardrone_lost_toggles)"/>
  </include>
  <!-- The ground computer's nodelets in the same manager: images pass by pointer. -->
  <include file="$(find deck_landing)/launch/ground.launch">
    <arg name="manager" value="$(arg manager)"/>
    <arg name="start_manager" value="false"/>
    <arg name="workers" value="$(arg workers)"/>
    <arg name="auto_start" value="$(arg auto_start)"/>
    <arg name="land" value="$(arg land)"/>
    <arg name="camera_switching" value="$(arg camera_switching)"/>
    <arg name="container" value="$(arg container)"/>
    <arg name="interface" value="$(arg interface)"/>
    <arg name="video_latency" value="$(arg video_latency)"/>
    <arg name="velocity_hold" value="$(arg velocity_hold)"/>
  </include>

  <!-- the pad and the drone drawn in the truth frames (rviz moves them with tf) -->
  <node if="$(arg rviz)" pkg="deck_landing" type="scene_markers" name="scene_markers"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find deck_landing)/rviz/deck_landing.rviz"/>
</launch>
