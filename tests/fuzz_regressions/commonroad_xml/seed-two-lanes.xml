<?xml version="1.0"?>
<commonRoad commonRoadVersion="2020a" timeStepSize="0.1" benchmarkID="ZAM_Seed-1_1_T-1">
  <lanelet id="1">
    <leftBound><point><x>-50</x><y>1.75</y></point><point><x>50</x><y>1.75</y></point></leftBound>
    <rightBound><point><x>-50</x><y>-1.75</y></point><point><x>50</x><y>-1.75</y></point></rightBound>
    <adjacentLeft ref="2" drivingDir="same"/>
  </lanelet>
  <lanelet id="2">
    <leftBound><point><x>-50</x><y>5.25</y></point><point><x>50</x><y>5.25</y></point></leftBound>
    <rightBound><point><x>-50</x><y>1.75</y></point><point><x>50</x><y>1.75</y></point></rightBound>
    <adjacentRight ref="1" drivingDir="same"/>
  </lanelet>
  <dynamicObstacle id="10">
    <type>car</type>
    <shape><rectangle><length>4.5</length><width>1.8</width></rectangle></shape>
    <initialState>
      <position><point><x>20</x><y>0</y></point></position>
      <orientation><exact>0</exact></orientation>
      <time><exact>0</exact></time>
      <velocity><exact>10</exact></velocity>
    </initialState>
    <trajectory>
      <state>
        <position><point><x>21</x><y>0.2</y></point></position>
        <orientation><exact>0.1</exact></orientation>
        <time><exact>1</exact></time>
        <velocity><exact>10</exact></velocity>
      </state>
    </trajectory>
  </dynamicObstacle>
  <staticObstacle id="11">
    <type>parkedVehicle</type>
    <shape><circle><radius>1</radius></circle></shape>
    <initialState>
      <position><point><x>40</x><y>3.5</y></point></position>
      <orientation><intervalStart>-0.1</intervalStart><intervalEnd>0.1</intervalEnd></orientation>
      <time><exact>0</exact></time>
    </initialState>
  </staticObstacle>
  <planningProblem id="20">
    <initialState>
      <position><point><x>0</x><y>0</y></point></position>
      <orientation><exact>0</exact></orientation>
      <time><exact>0</exact></time>
      <velocity><exact>12</exact></velocity>
    </initialState>
  </planningProblem>
</commonRoad>
