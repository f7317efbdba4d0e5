# Reference-renderer tests (analytic scenes, SPD ray statistics).
