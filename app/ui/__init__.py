"""The viser web app: server, scene, panels and the meshes it draws."""
