include(${PROJECT_SOURCE_DIR}/cmake/Embed.cmake)
luz_embed(TARGET luz_embedded_scenes SYMBOL luz_embedded_scenes BASE ${CMAKE_CURRENT_SOURCE_DIR}
          PREFIX scenes/ FILES default.json)
