<!-- The ROS core of a trial: nothing. scripts/run_trial sets ROS_ETC_DIR to this directory, where
     roslaunch looks for roscore.xml, because it starts the master itself: the stock roscore.xml
     would add only the /rosversion and /rosdistro parameters, each from a `rosversion` process that
     held roslaunch up ~0.2 s before it started any node, and rosout, which roslaunch starts only
     beside a master of its own (and which no part of a trial reads). -->
<launch/>
