<?xml version="1.0"?>
<model name="x"/>
