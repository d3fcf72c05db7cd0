# tests/controllers: one file per unit of controllers/; closed-loop tests run on the
# simulator's point-mass vehicle model (sp::vehicle_model).
sp_add_test(controllers_pid_test SOURCES pid_test.cpp LIBS sp::controllers)
sp_add_test(controllers_fuzzy_gain_scheduler_test SOURCES fuzzy_gain_scheduler_test.cpp
            LIBS sp::controllers)
sp_add_test(controllers_speed_controller_test SOURCES speed_controller_test.cpp
            LIBS sp::controllers sp::vehicle_model)
sp_add_test(controllers_speed_config_io_test SOURCES speed_config_io_test.cpp LIBS sp::controllers)
sp_add_test(controllers_curvature_limiter_test SOURCES curvature_limiter_test.cpp
            LIBS sp::controllers)
sp_add_test(controllers_step_metrics_test SOURCES step_metrics_test.cpp LIBS sp::controllers)
