<?xml version="1.0"?>
<!DOCTYPE commonRoad [ <!ENTITY big "aaaaaaaaaaaaaaaaaaaaaaaa"> <!ENTITY ext SYSTEM "file:///etc/passwd"> ]>
<commonRoad commonRoadVersion="2020a" timeStepSize="&big;">
  <lanelet id="&ext;"/>
</commonRoad>
