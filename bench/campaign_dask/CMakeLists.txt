# campaign_dask: avsim.campaign runs per second on Dask (local cluster of 1 and 2 workers, and a
# dask-scheduler with two dask-worker processes over TCP) against a plain loop, and the Dask
# overhead as a ratio. Not built by default; run it with:
#   cmake --build <build> --target campaign_dask_bench
if(TARGET avsim_python_core)
  add_custom_target(campaign_dask_bench
    COMMAND ${CMAKE_COMMAND} -E env "PYTHONPATH=$<TARGET_FILE_DIR:avsim_python_core>/.."
            /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/campaign_dask.py --data ${PROJECT_SOURCE_DIR}/data
    DEPENDS avsim_python_core
    USES_TERMINAL
    COMMENT "campaign_dask: avsim.campaign on Dask against a plain loop")
endif()
