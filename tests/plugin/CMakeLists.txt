# tests for plugin
