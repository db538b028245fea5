<!-- Flight controllers: plugins of deck_landing::FlightController (see the mission issue).
     Another package adds its own controllers by exporting its own file with
     <export><deck_landing plugin="${prefix}/my_controllers.xml"/></export>. -->
<class_libraries>
</class_libraries>
