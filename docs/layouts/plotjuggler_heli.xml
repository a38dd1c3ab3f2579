<?xml version='1.0' encoding='UTF-8'?>
<!-- PlotJuggler layout of a heli run's bag (docs/layouts.md): attitude, position, commands, observers. -->
<root>
 <tabbed_widget name="Main Window" parent="main_window">
  <Tab containers="1" tab_name="attitude">
   <Container>
    <DockSplitter orientation="-" sizes="0.333333;0.333333;0.333333" count="3">
      <DockArea name="roll">
       <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
        <range left="0" right="1" top="1" bottom="-1"/>
        <limitY/>
        <curve name="/heli/state/roll" color="#1f77b4"/>
        <curve name="/heli/state_estimate/roll" color="#d62728"/>
        <curve name="/heli/reference/attitude/x" color="#2ca02c"/>
        <curve name="/heli/attitude_setpoint/roll" color="#ff7f0e"/>
       </plot>
      </DockArea>
      <DockArea name="pitch">
       <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
        <range left="0" right="1" top="1" bottom="-1"/>
        <limitY/>
        <curve name="/heli/state/pitch" color="#1f77b4"/>
        <curve name="/heli/state_estimate/pitch" color="#d62728"/>
        <curve name="/heli/reference/attitude/y" color="#2ca02c"/>
        <curve name="/heli/attitude_setpoint/pitch" color="#ff7f0e"/>
       </plot>
      </DockArea>
      <DockArea name="yaw">
       <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
        <range left="0" right="1" top="1" bottom="-1"/>
        <limitY/>
        <curve name="/heli/state/yaw" color="#1f77b4"/>
        <curve name="/heli/state_estimate/yaw" color="#d62728"/>
        <curve name="/heli/reference/attitude/z" color="#2ca02c"/>
        <curve name="/heli/attitude_setpoint/yaw" color="#ff7f0e"/>
       </plot>
      </DockArea>
    </DockSplitter>
   </Container>
  </Tab>
  <Tab containers="1" tab_name="position">
   <Container>
    <DockSplitter orientation="-" sizes="0.333333;0.333333;0.333333" count="3">
      <DockArea name="north">
       <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
        <range left="0" right="1" top="1" bottom="-1"/>
        <limitY/>
        <curve name="/heli/state/position/x" color="#1f77b4"/>
        <curve name="/heli/reference/position/x" color="#d62728"/>
       </plot>
      </DockArea>
      <DockArea name="east">
       <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
        <range left="0" right="1" top="1" bottom="-1"/>
        <limitY/>
        <curve name="/heli/state/position/y" color="#1f77b4"/>
        <curve name="/heli/reference/position/y" color="#d62728"/>
       </plot>
      </DockArea>
      <DockArea name="down">
       <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
        <range left="0" right="1" top="1" bottom="-1"/>
        <limitY/>
        <curve name="/heli/state/position/z" color="#1f77b4"/>
        <curve name="/heli/reference/position/z" color="#d62728"/>
       </plot>
      </DockArea>
    </DockSplitter>
   </Container>
  </Tab>
  <Tab containers="1" tab_name="commands">
   <Container>
    <DockSplitter orientation="-" sizes="0.333333;0.333333;0.333333" count="3">
      <DockArea name="collective">
       <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
        <range left="0" right="1" top="1" bottom="-1"/>
        <limitY/>
        <curve name="/heli/rotor_cmd/inputs/collective" color="#1f77b4"/>
        <curve name="/heli/state/applied_inputs/collective" color="#d62728"/>
       </plot>
      </DockArea>
      <DockArea name="cyclic">
       <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
        <range left="0" right="1" top="1" bottom="-1"/>
        <limitY/>
        <curve name="/heli/rotor_cmd/inputs/lon_cyclic" color="#1f77b4"/>
        <curve name="/heli/rotor_cmd/inputs/lat_cyclic" color="#d62728"/>
       </plot>
      </DockArea>
      <DockArea name="tail">
       <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
        <range left="0" right="1" top="1" bottom="-1"/>
        <limitY/>
        <curve name="/heli/rotor_cmd/inputs/tail_collective" color="#1f77b4"/>
       </plot>
      </DockArea>
    </DockSplitter>
   </Container>
  </Tab>
  <Tab containers="1" tab_name="observers">
   <Container>
    <DockSplitter orientation="-" sizes="0.500000;0.500000" count="2">
      <DockArea name="attitude x3_hat">
       <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
        <range left="0" right="1" top="1" bottom="-1"/>
        <limitY/>
        <curve name="/heli/observer/attitude/channels[0]/x3_hat" color="#1f77b4"/>
        <curve name="/heli/observer/attitude/channels[1]/x3_hat" color="#d62728"/>
        <curve name="/heli/observer/attitude/channels[2]/x3_hat" color="#2ca02c"/>
       </plot>
      </DockArea>
      <DockArea name="position x3_hat">
       <plot style="Lines" mode="TimeSeries" flip_x="false" flip_y="false">
        <range left="0" right="1" top="1" bottom="-1"/>
        <limitY/>
        <curve name="/heli/observer/position/channels[0]/x3_hat" color="#1f77b4"/>
        <curve name="/heli/observer/position/channels[1]/x3_hat" color="#d62728"/>
        <curve name="/heli/observer/position/channels[2]/x3_hat" color="#2ca02c"/>
       </plot>
      </DockArea>
    </DockSplitter>
   </Container>
  </Tab>
  <currentTabIndex index="0"/>
 </tabbed_widget>
 <use_relative_time_offset enabled="1"/>
 <Plugins>
  <plugin ID="DataLoad ROS2 bags">
   <use_header_stamp value="true"/>
   <discard_large_arrays value="true"/>
   <max_array_size value="100"/>
   <boolean_strings_to_number value="true"/>
   <remove_suffix_from_strings value="true"/>
  </plugin>
 </Plugins>
 <previouslyLoaded_Datafiles/>
 <customMathEquations/>
 <snippets/>
</root>
