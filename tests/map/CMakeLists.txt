# tests for map
